# The BlueROV2 Heavy holding a station at 3 m depth in waves, navigating: station-keeping-nav.yaml
# (IMU, DVL with bottom-lock losses, depth, compass, late USBL fixes with outliers, fused by the
# ESKF of docs/navigation.md) in station-keeping-waves.yaml's sea (docs/waves.md). The
# controllers see the estimate; their metrics are against the truth. The base of
# studies/bluerov2-navigation.yaml.
name: bluerov2-station-keeping-nav-waves
description: >-
  BlueROV2 Heavy station keeping at 3 m depth in a JONSWAP sea (Hs 0.5 m, Tp 6 s), navigating
  with IMU + DVL + depth + compass + USBL through the ESKF; FDO-NTSMC against PID and ISMC in
  6 DOF.
vehicle: ../../vehicles/bluerov2-heavy.yaml

simulation:
  horizon: 120           # s
  plant_step: 0.001      # s
  control_period: 0.01   # s: a 100 Hz controller, the IMU's rate
  log_decimation: 5      # CSV row every 0.05 s
  settling_time: 20      # s

initial:
  eta: [0.4, -0.3, 3.3, 0, 0, 0.3]   # m, rad: displaced from the station
  nu: [0, 0, 0, 0, 0, 0]

reference:
  waypoints:   # one pose held: the station, 3 m deep
    points:
      - {t: 0,   pose: [0, 0, 3, 0, 0, 0]}
      - {t: 120, pose: [0, 0, 3, 0, 0, 0]}

environment:
  waves:
    jonswap: {Hs: 0.5, Tp: 6, gamma: 3.3}   # m, s, -
    direction: 0.785    # rad: travelling towards north-east
    spreading: 1        # cos^2 around it
    components: 200     # frequencies in [0.52, 5.2] rad/s (half to five times the peak)

sensors:
  # A navigation-grade set for a small ROV (docs/navigation.md): the ESKF fuses them and the
  # controller sees its estimate, not the truth.
  imu:
    rate: 100                                                   # Hz
    accel_noise: 0.02                                           # m/s^2 per sample
    gyro_noise: 0.002                                           # rad/s per sample
    accel_bias: {constant: [0.05, -0.04, 0.03], random_walk: 2.0e-4}   # m/s^2, m/s^2/sqrt(s)
    gyro_bias: {constant: [0.002, -0.001, 0.003], random_walk: 2.0e-5}  # rad/s, rad/s/sqrt(s)
  dvl: {rate: 5, noise: 0.01, dropout_rate: 0.02, dropout_duration: 3}  # Hz, m/s, 1/s, s
  depth: {rate: 10, noise: 0.02}                                # Hz, m
  compass: {rate: 10, noise: 0.01}                              # Hz, rad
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
    # The filter starts 0.5 m and 0.05 rad of heading off the true initial state; its biases
    # unknown (zero).
    initial_error: {position: [0.5, -0.5, 0.2], velocity: [0, 0, 0], attitude: [0, 0, 0.05]}
    initial_sigma: {position: 1, velocity: 0.1, attitude: 0.1, accel_bias: 0.1, gyro_bias: 0.005}

seed: 1

controllers:
  fdo-ntsmc:
    ntsmc: {p: 5, q: 7, k: 2, alpha: 0.9, kappa: 8}
    fdo: {beta1: 2.2, beta2: 2.6, beta3: 0.8, L: 1}
  pid:
    pid: {kp: 3, ki: 1, kd: 3, kb: 1}
  ismc:
    ismc: {kp: 3, kd: 3, rho: 1, phi: 0.05}
