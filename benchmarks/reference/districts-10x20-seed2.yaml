format: 1
name: districts-10x20-seed2
traits: [capacity, arm, sensor]
map:
  bounds: [0, 0, 4000, 4000]
  obstacles:
  - rect: [861, 719, 113, 123]
  - rect: [868, 1151, 83, 82]
  - rect: [1085, 963, 93, 79]
  - rect: [1261, 736, 128, 67]
  - rect: [1300, 933, 87, 110]
  - rect: [1274, 1116, 116, 124]
  - rect: [2574, 902, 96, 96]
  - rect: [2998, 690, 78, 104]
  - rect: [2995, 1083, 104, 97]
  - rect: [2793, 3098, 105, 71]
  - rect: [2784, 3277, 87, 68]
  - rect: [3017, 2879, 71, 99]
  - rect: [3210, 2877, 95, 110]
  - rect: [3180, 3303, 104, 88]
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
- name: van2
  type: van
  start: [2000, 2020]
- name: truck3
  type: truck
  start: [2020, 2020]
- name: truck4
  type: truck
  start: [2040, 2020]
- name: scout2
  type: scout
  start: [2060, 2020]
- name: truck5
  type: truck
  start: [2000, 2040]
- name: van3
  type: van
  start: [2020, 2040]
tasks:
- name: A1
  kind: survey
  origin: [1017, 823]
  duration: 130
  requires: {sensor: 1}
- name: B2
  kind: clear
  origin: [3136, 853]
  duration: 540
  requires: {capacity: 1800, arm: 1}
- name: C3
  kind: clear
  origin: [3200, 3090]
  duration: 530
  requires: {capacity: 1200, arm: 1}
- name: C4
  kind: survey
  origin: [2742, 2997]
  duration: 310
  requires: {sensor: 1}
- name: B5
  kind: deliver
  origin: [2571, 1043]
  destination: [2661, 1219]
  duration: 130
  requires: {capacity: 800}
- name: C6
  kind: clear
  origin: [2851, 2878]
  duration: 440
  requires: {capacity: 700, arm: 1}
- name: B7
  kind: deliver
  origin: [2937, 1191]
  destination: [2567, 1096]
  duration: 180
  requires: {capacity: 700}
- name: C8
  kind: clear
  origin: [3109, 2891]
  duration: 370
  requires: {capacity: 600, arm: 1}
- name: C9
  kind: clear
  origin: [3113, 3133]
  duration: 430
  requires: {capacity: 2000, arm: 1}
- name: B10
  kind: deliver
  origin: [2864, 990]
  destination: [3012, 916]
  duration: 110
  requires: {capacity: 700}
- name: B11
  kind: survey
  origin: [3121, 661]
  duration: 400
  requires: {sensor: 1}
- name: C12
  kind: clear
  origin: [2967, 3356]
  duration: 490
  requires: {capacity: 1900, arm: 1}
- name: C13
  kind: deliver
  origin: [3116, 2941]
  destination: [3027, 3155]
  duration: 130
  requires: {capacity: 350}
- name: A14
  kind: clear
  origin: [1177, 681]
  duration: 300
  requires: {capacity: 2800, arm: 1}
- name: B15
  kind: survey
  origin: [2822, 757]
  duration: 240
  requires: {sensor: 1}
- name: A16
  kind: survey
  origin: [980, 996]
  duration: 350
  requires: {sensor: 1}
- name: C17
  kind: clear
  origin: [2810, 3407]
  duration: 340
  requires: {capacity: 2900, arm: 1}
- name: B18
  kind: clear
  origin: [2794, 1019]
  duration: 480
  requires: {capacity: 1400, arm: 1}
- name: B19
  kind: survey
  origin: [2914, 686]
  duration: 320
  requires: {sensor: 1}
- name: C20
  kind: survey
  origin: [3022, 3146]
  duration: 300
  requires: {sensor: 1}
