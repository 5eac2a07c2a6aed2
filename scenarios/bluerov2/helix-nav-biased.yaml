# helix-nav.yaml with biased aiding sensors: the DVL reads 3, -2, 1 cm/s high, the depth sensor
# 5 cm deep, the compass 0.02 rad to starboard (each about three times its noise, with slow
# walks). The filter estimates those three biases as states (estimator.eskf.aiding_biases: 20
# error states, docs/navigation.md); without that key it would widen their noise instead and
# be inconsistent (mean NEES far above 2d). Compare:
#   uuvtrack run scenarios/bluerov2/helix-nav-biased.yaml --out X
#   uuvtrack run scenarios/bluerov2/helix-nav-biased.yaml --out Y \
#     --set 'estimator.eskf.aiding_biases=[]'
name: bluerov2-helix-nav-biased
description: >-
  BlueROV2 Heavy on a diving helix with a biased DVL, depth sensor and compass, whose biases the
  ESKF estimates; FDO-NTSMC against PID and ISMC in 6 DOF.
vehicle: ../../vehicles/bluerov2-heavy.yaml

simulation:
  horizon: 120           # s: two laps after the ramp
  plant_step: 0.001      # s
  control_period: 0.01   # s: a 100 Hz controller, the IMU's rate
  log_decimation: 5      # CSV row every 0.05 s
  settling_time: 20      # s

initial:
  eta: [2.3, -0.2, 2.2, 0, 0, 1.67]   # m, rad: off the helix's start (2, 0, 2, 0, 0, pi/2)
  nu: [0, 0, 0, 0, 0, 0]

reference:
  helix: {center: [0, 0, 2], radius: 2, period: 60, vertical_speed: 0.02, heading: tangent, ramp: 10}

sensors:
  # A navigation-grade set for a small ROV (docs/navigation.md): the ESKF fuses them and the
  # controller sees its estimate, not the truth.
  imu:
    rate: 100                                                   # Hz
    accel_noise: 0.02                                           # m/s^2 per sample
    gyro_noise: 0.002                                           # rad/s per sample
    accel_bias: {constant: [0.05, -0.04, 0.03], random_walk: 2.0e-4}   # m/s^2, m/s^2/sqrt(s)
    gyro_bias: {constant: [0.002, -0.001, 0.003], random_walk: 2.0e-5}  # rad/s, rad/s/sqrt(s)
  dvl:
    rate: 5                                                     # Hz
    noise: 0.01                                                 # m/s
    bias: {constant: [0.03, -0.02, 0.01], random_walk: 1.0e-4}  # m/s, m/s/sqrt(s)
    dropout_rate: 0.02                                          # bottom-lock losses per s
    dropout_duration: 3                                         # s
  depth:
    rate: 10                                                    # Hz
    noise: 0.02                                                 # m
    bias: {constant: 0.05, random_walk: 1.0e-4}                 # m, m/sqrt(s)
  compass:
    rate: 10                                                    # Hz
    noise: 0.01                                                 # rad
    bias: {constant: 0.02, random_walk: 1.0e-5}                 # rad, rad/sqrt(s)
  usbl:
    rate: 1                    # Hz
    delay: 0.5                 # s: the acoustic round trip and processing
    noise: 0.1                 # m at zero range
    noise_per_metre: 0.01      # m per m of slant range
    transceiver: [0, 0, 0]     # NED, m: on the surface above the origin
    outlier_probability: 0.03  # of the fixes
    outlier_size: 20           # m

estimator:
  eskf:
    gate_probability: 0.999
    aiding_biases: [dvl, depth, compass]   # their biases are states, with the walks above
    # The filter starts 0.5 m and 0.05 rad of heading off the true initial state; its biases
    # unknown (zero).
    initial_error: {position: [0.5, -0.5, 0.2], velocity: [0, 0, 0], attitude: [0, 0, 0.05]}
    initial_sigma: {position: 1, velocity: 0.1, attitude: 0.1, accel_bias: 0.1, gyro_bias: 0.005}

seed: 1

# Gains as in helix-real-plant.yaml for FDO-NTSMC (L = 1: an observer fed an estimate must be
# slow), and the baselines' gains of scenarios/baselines.
controllers:
  fdo-ntsmc:
    ntsmc: {p: 5, q: 7, k: 2, alpha: 0.9, kappa: 8}
    fdo: {beta1: 2.2, beta2: 2.6, beta3: 0.8, L: 1}
  pid:
    pid: {kp: 3, ki: 1, kd: 3, kb: 1}
  ismc:
    ismc: {kp: 3, kd: 3, rho: 1, phi: 0.05}
