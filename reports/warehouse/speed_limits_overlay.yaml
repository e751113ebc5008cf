# Speed caps from two rules, the lower where both cap a section (the comment names the one that set it):
#   tolerance: sigma across <= localization.tolerance.across (speed_limits.csv)
#   corridor: 3 sigma across within half the width (critical_points.csv)
# apply with: robotraffic run SCENARIO --overlay THIS_FILE
speed_limits:
  r0c2-r1c2: 0.44  # tolerance: sigma across <= localization.tolerance.across (speed_limits.csv)
  r0c3-r1c3: 0.44  # tolerance: sigma across <= localization.tolerance.across (speed_limits.csv)
  r2c0-r2c1: 0.42  # tolerance: sigma across <= localization.tolerance.across (speed_limits.csv)
  r3c0-r3c1: 0.42  # tolerance: sigma across <= localization.tolerance.across (speed_limits.csv)
  r6c0-r6c1: 0.42  # tolerance: sigma across <= localization.tolerance.across (speed_limits.csv)
  r7c0-r7c1: 0.42  # tolerance: sigma across <= localization.tolerance.across (speed_limits.csv)
  r7c2-r8c2: 0.68  # tolerance: sigma across <= localization.tolerance.across (speed_limits.csv)
  r7c3-r8c3: 0.68  # tolerance: sigma across <= localization.tolerance.across (speed_limits.csv)
