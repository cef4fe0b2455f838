format: 1
name: districts-4x7-seed2
traits: [capacity, arm, sensor]
map:
  bounds: [0, 0, 4000, 4000]
  obstacles:
  - rect: [2657, 1104, 71, 123]
  - rect: [2861, 936, 83, 82]
  - rect: [3078, 748, 93, 79]
  - rect: [3054, 1121, 128, 67]
  - rect: [900, 2733, 87, 110]
  - rect: [874, 2916, 116, 124]
  - rect: [1064, 2748, 96, 96]
  - rect: [1288, 3136, 78, 104]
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
tasks:
- name: A1
  kind: clear
  origin: [2975, 966]
  duration: 310
  requires: {capacity: 1800, arm: 1}
- name: B2
  kind: survey
  origin: [1247, 2840]
  duration: 380
  requires: {sensor: 1}
- name: B3
  kind: deliver
  origin: [1092, 2911]
  destination: [1242, 3265]
  duration: 160
  requires: {capacity: 550}
- name: B4
  kind: deliver
  origin: [1298, 2924]
  destination: [1044, 2797]
  duration: 180
  requires: {capacity: 300}
- name: B5
  kind: clear
  origin: [1298, 3042]
  duration: 340
  requires: {capacity: 700, arm: 1}
- name: B6
  kind: clear
  origin: [1149, 2973]
  duration: 490
  requires: {capacity: 2100, arm: 1}
- name: B7
  kind: survey
  origin: [1093, 3243]
  duration: 350
  requires: {sensor: 1}
