# Navigation in waves: how the sea and the sensors set the tracking of a station-keeping
# BlueROV2 Heavy that sees the ESKF's estimate (docs/navigation.md, docs/waves.md).
#   uuvtrack study studies/bluerov2-navigation.yaml --out out/bluerov2-navigation --jobs 2
# A grid of the sea's significant height and the DVL's bottom-lock losses, each point run
# twice with a USBL noise drawn at random; FDO-NTSMC, PID and ISMC. Sensor and wave parameters
# are scenario keys like any other (sensors.dvl.dropout_rate, environment.waves.jonswap.Hs).
# 3 x 3 points x 2 runs x 3 controllers = 54 runs of 120 s in waves, a few seconds each.
#
# What varies:
# - environment.waves.jonswap.Hs, 0.25, 0.5 and 1 m (Tp 6 s, gamma 3.3: the scenario's);
# - sensors.dvl.dropout_rate, 0, 0.05 and 0.2 bottom-lock losses per second (3 s each);
# - sensors.usbl.noise, uniform in [0.05, 0.3] m at zero range (plus 1 cm per metre);
# - the sensors' noise, biases' walks, outliers and the sea's phases, seeded by the run index.
scenario: ../scenarios/bluerov2/station-keeping-nav-waves.yaml
controllers: [fdo-ntsmc, pid, ismc]
runs: 2
seed: 1
vary:
  - {key: environment.waves.jonswap.Hs, values: [0.25, 0.5, 1.0]}   # m
  - {key: sensors.dvl.dropout_rate, values: [0, 0.05, 0.2]}         # losses per s
  - {key: sensors.usbl.noise, uniform: [0.05, 0.3]}                  # m
