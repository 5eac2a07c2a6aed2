#pragma once
/// The navigation sensors of scenarios/bluerov2/helix-nav.yaml less its constant biases and DVL
/// dropouts, for the ESKF's tests and
/// its benchmark: an IMU at 100 Hz (accelerometer 0.02 m/s^2, gyro 0.002 rad/s per sample,
/// bias walks 2e-4 m/s^2/sqrt(s) and 2e-5 rad/s/sqrt(s)), a DVL at 5 Hz (0.01 m/s), depth and
/// compass at 10 Hz (0.02 m, 0.01 rad) and USBL fixes at 1 Hz, 0.5 s late (0.1 m plus
/// 0.01 m per metre of range).

#include "uuvtrack/sensing/navigation_sensors.h"

namespace uuvtrack {

inline NavigationSensorParams helix_nav_sensor_set() {
  NavigationSensorParams s;
  s.imu.rate_hz = 100;
  s.imu.accel_noise = 0.02;
  s.imu.gyro_noise = 0.002;
  s.imu.accel_bias.random_walk = 2e-4;
  s.imu.gyro_bias.random_walk = 2e-5;
  s.dvl.enabled = true;
  s.dvl.rate_hz = 5;
  s.dvl.noise = 0.01;
  s.depth.enabled = true;
  s.depth.rate_hz = 10;
  s.depth.noise = 0.02;
  s.compass.enabled = true;
  s.compass.rate_hz = 10;
  s.compass.noise = 0.01;
  s.usbl.enabled = true;
  s.usbl.rate_hz = 1;
  s.usbl.delay_s = 0.5;
  s.usbl.noise = 0.1;
  s.usbl.noise_per_metre = 0.01;
  return s;
}

}  // namespace uuvtrack
