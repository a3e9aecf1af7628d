# Sensor and odometry noise for realistic runs (launch with noise:=true). Odometry noise is a random walk
# in the spirit of amcl's differential model, so its size does not depend on the step: after 1 m straight
# the position error has a standard deviation of alpha3 (2 cm, 2 %), after 1 rad of turning the heading
# error has alpha1 (0.02 rad).
laser:
  noise_stddev: 0.01     # m, LDS-01 accuracy class
odom_noise:
  enabled: true
  alpha1: 0.02           # rad per sqrt(rad) turned: rotation from rotation
  alpha2: 0.01           # rad per sqrt(m) travelled: rotation from translation
  alpha3: 0.02           # m per sqrt(m) travelled: translation from translation
  alpha4: 0.005          # m per sqrt(rad) turned: translation from rotation
