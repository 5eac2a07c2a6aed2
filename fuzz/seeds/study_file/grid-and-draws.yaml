scenario: ../scenarios/paper/condition1.yaml
controllers: [fdo-ntsmc, bsmc]
runs: 2
seed: 1
vary:
  - {key: controllers.fdo-ntsmc.fdo.L, values: [20, 30]}
  - {key: vehicle.m, uniform: [0.8, 1.2], relative: true}
  - {key: vehicle.X_u, normal: [1.0, 0.1], relative: true}
