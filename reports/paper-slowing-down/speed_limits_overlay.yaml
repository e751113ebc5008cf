# Speed caps from two rules, the lower where both cap a section (the comment names the one that set it):
#   tolerance: sigma across <= localization.tolerance.across (speed_limits.csv)
#   corridor: 3 sigma across within half the width (critical_points.csv)
# apply with: robotraffic run SCENARIO --overlay THIS_FILE
speed_limits:
  S-m: 0.22  # tolerance: sigma across <= localization.tolerance.across (speed_limits.csv)
  m-E: 0.2  # tolerance: sigma across <= localization.tolerance.across (speed_limits.csv)
