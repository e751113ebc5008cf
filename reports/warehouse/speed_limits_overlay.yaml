# Speed caps from the critical points and the binding section limits of speed_limits.csv;
# apply with: robotraffic run SCENARIO --overlay THIS_FILE
speed_limits:
  r0c2-r1c2: 0.44
  r0c3-r1c3: 0.44
  r2c0-r2c1: 0.42
  r3c0-r3c1: 0.42
  r6c0-r6c1: 0.42
  r7c0-r7c1: 0.42
  r7c2-r8c2: 0.68
  r7c3-r8c3: 0.68
