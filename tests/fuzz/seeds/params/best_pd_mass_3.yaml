# blocksim tune tests/fuzz/fixtures/pd_mass_tune.yaml: best of 30 evaluations (seed 2)
# objective 2.2772429012723996
# use: blocksim run tests/fuzz/fixtures/pd_mass.yaml --params best.yaml
kp: 16.53975160526072
kd: 4.454894953296772
p.k: 6.920285207317072
