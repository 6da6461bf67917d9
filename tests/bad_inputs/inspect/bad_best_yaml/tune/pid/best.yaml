# a tuned parameter whose value never closes
"ctrl.kp[0]": [1, 2
