# Dust against vision in the office: two seeds (random victims, chairs, plants and
# lighting differ) × clear air, 15 m and 6 m of dust haze on the camera images. The
# VictimSensor's rays see through the dust, so its figures depend on the seed only.
# mjrescue sweep scenes/sweeps/office_dust_seeds.yaml --out out/office_dust --workers 2
description: Office drive, two seeds × three dust levels (vision against the VictimSensor)
scenario: scenarios/office_vision.yaml
duration_s: 45
grid:
  seeds: [7, 8]
  dust: [0, 15, 6]
