# Tuning that has to hold out of sample: the BlueROV2 Heavy's real plant (eight thrusters,
# noisy 10 Hz measurements 50 ms late, a Gauss-Markov current) with a mismatched model and a
# current whose speed and bearing vary from run to run. FDO-NTSMC, NTSMC and BSMC.
#   uuvtrack tune --study studies/bluerov2-tuning.yaml --controller bsmc --train 8 --test 16 \
#       --penalty chattering=1e-4 --budget 40 --out out/tune-bsmc
#   uuvtrack compare --study studies/bluerov2-tuning.yaml --train 8 --test 16 \
#       --penalty chattering=1e-4 --budget 40 --out out/compare-bluerov2
#   uuvtrack study studies/bluerov2-tuning.yaml --out out/bluerov2-study --jobs 2
# (the README's "Tuning out of sample" gives the table and what it cost).
#
# What varies, independently in every run:
# - the plant's mass, inertias, added masses and linear and quadratic damping derivatives, each
#   by a factor uniform in [0.8, 1.2] (+-20 %); W and B stay the vehicle file's. The vehicle.*
#   keys vary the plant only: the controllers keep the vehicle file's values as their model
#   (declared model mismatch, docs/studies.md);
# - the current's mean speed, uniform in [0.1, 0.3] m/s, and its mean bearing, uniform in
#   [-pi, pi] rad (the Gauss-Markov wander around them stays the scenario's);
# - the sensor noise and the current's wander, whose streams the run index seeds.
scenario: ../scenarios/bluerov2/helix-real-plant.yaml
controllers: [fdo-ntsmc, ntsmc, bsmc]
runs: 40
seed: 1
vary:
  - {key: environment.current.speed.mean, uniform: [0.1, 0.3]}       # m/s
  - {key: environment.current.direction.mean, uniform: [-pi, pi]}    # rad
  - {key: vehicle.m, uniform: [0.8, 1.2], relative: true}            # kg
  - {key: vehicle.I_x, uniform: [0.8, 1.2], relative: true}          # kg m^2
  - {key: vehicle.I_y, uniform: [0.8, 1.2], relative: true}
  - {key: vehicle.I_z, uniform: [0.8, 1.2], relative: true}
  - {key: vehicle.X_udot, uniform: [0.8, 1.2], relative: true}       # kg (added mass)
  - {key: vehicle.Y_vdot, uniform: [0.8, 1.2], relative: true}
  - {key: vehicle.Z_wdot, uniform: [0.8, 1.2], relative: true}
  - {key: vehicle.K_pdot, uniform: [0.8, 1.2], relative: true}       # kg m^2
  - {key: vehicle.M_qdot, uniform: [0.8, 1.2], relative: true}
  - {key: vehicle.N_rdot, uniform: [0.8, 1.2], relative: true}
  - {key: vehicle.X_u, uniform: [0.8, 1.2], relative: true}          # N s/m (linear damping)
  - {key: vehicle.Z_w, uniform: [0.8, 1.2], relative: true}
  - {key: vehicle.M_q, uniform: [0.8, 1.2], relative: true}          # N m s/rad
  - {key: vehicle.X_uu, uniform: [0.8, 1.2], relative: true}         # N s^2/m^2 (quadratic)
  - {key: vehicle.Y_vv, uniform: [0.8, 1.2], relative: true}
  - {key: vehicle.Z_ww, uniform: [0.8, 1.2], relative: true}
  - {key: vehicle.K_pp, uniform: [0.8, 1.2], relative: true}         # N m s^2/rad^2
  - {key: vehicle.M_qq, uniform: [0.8, 1.2], relative: true}
  - {key: vehicle.N_rr, uniform: [0.8, 1.2], relative: true}
