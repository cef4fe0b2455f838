format: 1
name: districts-10x20-seed0
traits: [capacity, arm, sensor]
map:
  bounds: [0, 0, 4000, 4000]
  obstacles:
  - rect: [2556, 973, 125, 101]
  - rect: [2762, 587, 118, 91]
  - rect: [2806, 966, 67, 70]
  - rect: [2964, 579, 100, 96]
  - rect: [2994, 799, 66, 65]
  - rect: [564, 2633, 107, 95]
  - rect: [741, 2810, 129, 122]
  - rect: [746, 3022, 112, 89]
  - rect: [960, 3010, 97, 109]
  - rect: [2876, 2820, 86, 98]
  - rect: [2886, 3195, 90, 112]
  - rect: [3114, 3196, 70, 117]
  - rect: [3270, 2819, 68, 102]
  - rect: [3262, 3204, 94, 115]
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
- name: truck2
  type: truck
  start: [2060, 2000]
- name: truck3
  type: truck
  start: [2000, 2020]
- name: van2
  type: van
  start: [2020, 2020]
- name: truck4
  type: truck
  start: [2040, 2020]
- name: van3
  type: van
  start: [2060, 2020]
- name: truck5
  type: truck
  start: [2000, 2040]
- name: scout2
  type: scout
  start: [2020, 2040]
tasks:
- name: A1
  kind: deliver
  origin: [2759, 1053]
  destination: [2524, 601]
  duration: 170
  requires: {capacity: 250}
- name: B2
  kind: deliver
  origin: [1095, 2786]
  destination: [595, 2880]
  duration: 180
  requires: {capacity: 400}
- name: C3
  kind: deliver
  origin: [3360, 2897]
  destination: [3114, 2956]
  duration: 90
  requires: {capacity: 750}
- name: B4
  kind: deliver
  origin: [987, 3153]
  destination: [665, 2826]
  duration: 130
  requires: {capacity: 600}
- name: B5
  kind: deliver
  origin: [772, 2985]
  destination: [530, 3059]
  duration: 150
  requires: {capacity: 300}
- name: C6
  kind: clear
  origin: [3258, 2946]
  duration: 300
  requires: {capacity: 700, arm: 1}
- name: C7
  kind: survey
  origin: [3384, 2921]
  duration: 130
  requires: {sensor: 1}
- name: C8
  kind: deliver
  origin: [3201, 2800]
  destination: [3216, 2966]
  duration: 80
  requires: {capacity: 450}
- name: B9
  kind: deliver
  origin: [590, 2907]
  destination: [963, 2725]
  duration: 90
  requires: {capacity: 350}
- name: C10
  kind: deliver
  origin: [3307, 3112]
  destination: [3341, 3093]
  duration: 150
  requires: {capacity: 700}
- name: B11
  kind: survey
  origin: [779, 2743]
  duration: 250
  requires: {sensor: 1}
- name: B12
  kind: deliver
  origin: [882, 2996]
  destination: [1082, 2952]
  duration: 100
  requires: {capacity: 250}
- name: C13
  kind: survey
  origin: [3158, 2775]
  duration: 360
  requires: {sensor: 1}
- name: B14
  kind: clear
  origin: [998, 2814]
  duration: 310
  requires: {capacity: 2800, arm: 1}
- name: C15
  kind: clear
  origin: [3300, 3009]
  duration: 560
  requires: {capacity: 2600, arm: 1}
- name: C16
  kind: clear
  origin: [2887, 2979]
  duration: 330
  requires: {capacity: 700, arm: 1}
- name: C17
  kind: survey
  origin: [3141, 2924]
  duration: 390
  requires: {sensor: 1}
- name: A18
  kind: deliver
  origin: [2938, 1002]
  destination: [2592, 552]
  duration: 170
  requires: {capacity: 450}
- name: C19
  kind: clear
  origin: [2861, 3019]
  duration: 430
  requires: {capacity: 1300, arm: 1}
- name: C20
  kind: deliver
  origin: [3119, 3176]
  destination: [3292, 2764]
  duration: 100
  requires: {capacity: 800}
