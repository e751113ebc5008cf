# Speed caps from two rules, the lower where both cap a section (the comment names the one that set it):
#   tolerance: sigma across <= localization.tolerance.across (speed_limits.csv)
#   corridor: 3 sigma across within half the width (critical_points.csv)
# apply with: robotraffic run SCENARIO --overlay THIS_FILE
speed_limits:
  A1-A2: 0.49  # tolerance: sigma across <= localization.tolerance.across (speed_limits.csv)
  A2-A3: 0.19  # tolerance: sigma across <= localization.tolerance.across (speed_limits.csv)
  A2-E1: 0.83  # tolerance: sigma across <= localization.tolerance.across (speed_limits.csv)
  A4-C: 0.31  # tolerance: sigma across <= localization.tolerance.across (speed_limits.csv)
  B1-B2: 0.48  # corridor: 3 sigma across within half the width (critical_points.csv)
  B3-D2: 0.18  # tolerance: sigma across <= localization.tolerance.across (speed_limits.csv)
  C-B1: 0.18  # tolerance: sigma across <= localization.tolerance.across (speed_limits.csv)
  E2-B1: 0.31  # tolerance: sigma across <= localization.tolerance.across (speed_limits.csv)
