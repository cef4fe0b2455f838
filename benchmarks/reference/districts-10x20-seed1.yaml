format: 1
name: districts-10x20-seed1
traits: [capacity, arm, sensor]
map:
  bounds: [0, 0, 4000, 4000]
  obstacles:
  - rect: [613, 1067, 92, 107]
  - rect: [813, 870, 66, 118]
  - rect: [798, 1121, 117, 73]
  - rect: [803, 1268, 73, 124]
  - rect: [1015, 1068, 82, 97]
  - rect: [2915, 837, 129, 126]
  - rect: [3121, 653, 75, 84]
  - rect: [3328, 850, 106, 112]
  - rect: [3338, 1061, 95, 95]
  - rect: [2662, 2887, 121, 118]
  - rect: [2665, 3104, 120, 109]
  - rect: [2673, 3285, 114, 100]
  - rect: [2876, 3093, 110, 101]
  - rect: [2906, 3317, 77, 79]
  - rect: [3062, 3106, 121, 105]
robot_types:
  truck:
    speed: 5
    traits: {capacity: 2500, arm: 1}
  van:
    speed: 9
    traits: {capacity: 800}
  scout:
    speed: 11
    traits: {capacity: 100, sensor: 1}
robots:
- name: truck1
  type: truck
  start: [2000, 2000]
- name: van1
  type: van
  start: [2020, 2000]
- name: scout1
  type: scout
  start: [2040, 2000]
- name: scout2
  type: scout
  start: [2060, 2000]
- name: scout3
  type: scout
  start: [2000, 2020]
- name: truck2
  type: truck
  start: [2020, 2020]
- name: truck3
  type: truck
  start: [2040, 2020]
- name: van2
  type: van
  start: [2060, 2020]
- name: scout4
  type: scout
  start: [2000, 2040]
- name: scout5
  type: scout
  start: [2020, 2040]
tasks:
- name: A1
  kind: clear
  origin: [561, 1211]
  duration: 380
  requires: {capacity: 1900, arm: 1}
- name: B2
  kind: clear
  origin: [3133, 817]
  duration: 490
  requires: {capacity: 2400, arm: 1}
- name: C3
  kind: deliver
  origin: [2853, 3151]
  destination: [3017, 2943]
  duration: 110
  requires: {capacity: 750}
- name: C4
  kind: survey
  origin: [3146, 2898]
  duration: 350
  requires: {sensor: 1}
- name: C5
  kind: clear
  origin: [3205, 3174]
  duration: 570
  requires: {capacity: 1000, arm: 1}
- name: C6
  kind: deliver
  origin: [2811, 2891]
  destination: [3164, 3002]
  duration: 170
  requires: {capacity: 650}
- name: C7
  kind: survey
  origin: [3089, 2925]
  duration: 150
  requires: {sensor: 1}
- name: C8
  kind: survey
  origin: [2851, 3136]
  duration: 310
  requires: {sensor: 1}
- name: A9
  kind: survey
  origin: [976, 1266]
  duration: 280
  requires: {sensor: 1}
- name: C10
  kind: survey
  origin: [2844, 3191]
  duration: 220
  requires: {sensor: 1}
- name: A11
  kind: clear
  origin: [583, 952]
  duration: 420
  requires: {capacity: 1200, arm: 1}
- name: C12
  kind: clear
  origin: [3054, 3036]
  duration: 580
  requires: {capacity: 1900, arm: 1}
- name: A13
  kind: deliver
  origin: [1086, 1295]
  destination: [651, 1305]
  duration: 150
  requires: {capacity: 650}
- name: C14
  kind: survey
  origin: [2830, 3399]
  duration: 400
  requires: {sensor: 1}
- name: A15
  kind: survey
  origin: [971, 1167]
  duration: 140
  requires: {sensor: 1}
- name: B16
  kind: survey
  origin: [3217, 726]
  duration: 190
  requires: {sensor: 1}
- name: A17
  kind: survey
  origin: [636, 994]
  duration: 340
  requires: {sensor: 1}
- name: C18
  kind: clear
  origin: [3164, 3310]
  duration: 540
  requires: {capacity: 1800, arm: 1}
- name: A19
  kind: clear
  origin: [609, 1409]
  duration: 450
  requires: {capacity: 1500, arm: 1}
- name: B20
  kind: clear
  origin: [3262, 1108]
  duration: 540
  requires: {capacity: 800, arm: 1}
