# blocksim tune tests/fuzz/fixtures/pd_mass_resume_tune.yaml: best of 6 evaluations (seed 7)
# objective 0.3876206311449487
# use: blocksim run tests/fuzz/fixtures/pd_mass.yaml --params best.yaml
kp: 21.92196935116972
kd: 3.4198172204111374
