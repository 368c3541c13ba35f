# A house: four rooms, or a living room and two rooms, with dining and study furniture.
name: house
split: test
description: Family house with living room, dining table and bedrooms; armchairs, shelves and pictures
layout: house
variants: [two_by_two, three_rooms]
size_m: {x: [10, 14], y: [8, 12], z: [2.5, 2.8]}
lighting: [lamps, emergency]
floor: [wood_floor, carpet, tiles]
walls: [plaster, brick]
victims: [2, 4]
chairs: [5, 8]
plants: [2, 4]
clutter: [6, 10]
clutter_kinds: [box, picture, poster, ball, table, debris]
postures: [sitting, kneeling, lying_back, lying_front, lying_side, standing]
