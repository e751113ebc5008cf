# Speed caps from the critical points and the binding section limits of speed_limits.csv;
# apply with: robotraffic run SCENARIO --overlay THIS_FILE
speed_limits: {}
