# An earthquake site: broken wall stumps of a collapsed building, or an open rubble field.
name: rubble
split: test
description: Collapsed building / rubble field with broken walls, fallen slabs, buried and lying victims
layout: rubble
variants: [collapsed_building, rubble_field]
size_m: {x: [20, 28], y: [18, 26], z: [5, 6]}
lighting: [sun, sun, emergency]
time_of_day_h: [6, 18]
floor: [gravel, concrete]
walls: [concrete, brick]
victims: [3, 6]
chairs: [1, 3]
plants: [1, 2]
clutter: [10, 16]
clutter_kinds: [debris, rubble, tyre, barrel, box, ball]
postures: [buried, buried, lying_back, lying_front, lying_side, sitting, kneeling]
