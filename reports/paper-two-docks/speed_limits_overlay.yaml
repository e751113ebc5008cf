# Speed caps from the critical points; apply with: robotraffic run SCENARIO --overlay THIS_FILE
speed_limits: {}
