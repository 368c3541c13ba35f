# Office floor: a corridor with cellular offices, or an open-plan floor with desk clusters.
name: office
split: train
description: Office floor with cellular rooms off a corridor or open-plan desks; chairs at desks, plants by walls
layout: office
variants: [cellular, open_plan]
size_m: {x: [20, 28], y: [12, 16], z: [2.8, 3.2]}
lighting: [lamps, lamps, emergency]
floor: [carpet, tiles, wood_floor]
walls: [plaster, brick, concrete]
victims: [3, 5]
chairs: [6, 10]
plants: [2, 4]
clutter: [8, 14]
clutter_kinds: [box, shelf, picture, poster, ball, debris, round_sign, barrel]
postures: [standing, sitting, kneeling, lying_back, lying_front, lying_side]
