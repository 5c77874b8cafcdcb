# The issue's acceptance conditions: a 3 m/s mean wind across the bridge (towards +y, onto the
# right face) with moderate Dryden turbulence, and one 8 m/s gust two minutes in.
# Fly with: bridgeinspect simulate examples/paper-five-span.yaml --mission
#           examples/missions/windy.yaml --seed 1 --out out/windy
wind:
  mean_speed_mps: 3
  toward_deg: 90
  turbulence_scale: 1.0       # MIL-F-8785C "moderate" at this wind speed
  gusts:
    - {start_s: 120, duration_s: 2, peak_mps: 8, toward_deg: 90}
sim:
  seed: 1
