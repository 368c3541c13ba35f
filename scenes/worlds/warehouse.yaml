# A warehouse: aisles of shelving, or bulk storage of boxes and barrels; an office corner.
name: warehouse
split: train
description: Warehouse with shelving aisles or bulk storage, a loading bay and an office desk
layout: warehouse
variants: [aisles, bulk]
size_m: {x: [24, 34], y: [16, 22], z: [6, 8]}
lighting: [lamps, emergency]
floor: [concrete]
walls: [concrete, brick]
victims: [3, 5]
chairs: [2, 4]
plants: [1, 2]
clutter: [10, 16]
clutter_kinds: [box, barrel, tyre, debris, ball, round_sign]
postures: [standing, sitting, kneeling, lying_back, lying_front, lying_side, buried]
