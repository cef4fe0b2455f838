format: 1
name: districts-20x40-seed0
traits: [capacity, arm, sensor]
map:
  bounds: [0, 0, 6000, 6000]
  obstacles:
  - rect: [949, 949, 65, 115]
  - rect: [1117, 765, 76, 70]
  - rect: [1105, 936, 92, 65]
  - rect: [1322, 964, 109, 95]
  - rect: [2778, 1329, 129, 122]
  - rect: [2983, 941, 112, 89]
  - rect: [3197, 929, 97, 109]
  - rect: [3193, 1149, 86, 98]
  - rect: [4852, 788, 90, 112]
  - rect: [5080, 789, 70, 117]
  - rect: [5036, 1012, 68, 102]
  - rect: [5228, 797, 94, 115]
  - rect: [5230, 990, 91, 127]
  - rect: [5245, 1194, 103, 124]
  - rect: [757, 2971, 78, 107]
  - rect: [975, 2765, 106, 96]
  - rect: [973, 2960, 97, 127]
  - rect: [1152, 2767, 130, 120]
  - rect: [1160, 2984, 92, 99]
  - rect: [1187, 3171, 83, 113]
  - rect: [4965, 2862, 73, 113]
  - rect: [5113, 2654, 72, 122]
  - rect: [5120, 3047, 99, 129]
  - rect: [5349, 2886, 86, 80]
  - rect: [2886, 4817, 93, 100]
  - rect: [2864, 5215, 118, 113]
  - rect: [3063, 4804, 126, 112]
  - rect: [3063, 5204, 124, 126]
  - rect: [3267, 5022, 107, 87]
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
  start: [3000, 3000]
- name: van1
  type: van
  start: [3020, 3000]
- name: scout1
  type: scout
  start: [3040, 3000]
- name: van2
  type: van
  start: [3060, 3000]
- name: truck2
  type: truck
  start: [3000, 3020]
- name: truck3
  type: truck
  start: [3020, 3020]
- name: scout2
  type: scout
  start: [3040, 3020]
- name: truck4
  type: truck
  start: [3060, 3020]
- name: truck5
  type: truck
  start: [3000, 3040]
- name: truck6
  type: truck
  start: [3020, 3040]
- name: van3
  type: van
  start: [3040, 3040]
- name: van4
  type: van
  start: [3060, 3040]
- name: scout3
  type: scout
  start: [3000, 3060]
- name: van5
  type: van
  start: [3020, 3060]
- name: truck7
  type: truck
  start: [3040, 3060]
- name: van6
  type: van
  start: [3060, 3060]
- name: scout4
  type: scout
  start: [3000, 3080]
- name: van7
  type: van
  start: [3020, 3080]
- name: scout5
  type: scout
  start: [3040, 3080]
- name: van8
  type: van
  start: [3060, 3080]
tasks:
- name: A1
  kind: clear
  origin: [1402, 1248]
  duration: 470
  requires: {capacity: 1900, arm: 1}
- name: B2
  kind: survey
  origin: [2927, 942]
  duration: 270
  requires: {sensor: 1}
- name: C3
  kind: survey
  origin: [5382, 1021]
  duration: 120
  requires: {sensor: 1}
- name: D4
  kind: deliver
  origin: [1162, 3311]
  destination: [1297, 2916]
  duration: 160
  requires: {capacity: 300}
- name: E5
  kind: survey
  origin: [5222, 2728]
  duration: 310
  requires: {sensor: 1}
- name: F6
  kind: survey
  origin: [3405, 4821]
  duration: 140
  requires: {sensor: 1}
- name: A7
  kind: survey
  origin: [1199, 1148]
  duration: 210
  requires: {sensor: 1}
- name: C8
  kind: clear
  origin: [4898, 1311]
  duration: 310
  requires: {capacity: 2300, arm: 1}
- name: B9
  kind: clear
  origin: [3179, 1080]
  duration: 420
  requires: {capacity: 3000, arm: 1}
- name: D10
  kind: survey
  origin: [761, 2802]
  duration: 140
  requires: {sensor: 1}
- name: F11
  kind: deliver
  origin: [3231, 5150]
  destination: [3419, 5067]
  duration: 60
  requires: {capacity: 300}
- name: A12
  kind: survey
  origin: [1080, 892]
  duration: 150
  requires: {sensor: 1}
- name: E13
  kind: survey
  origin: [5301, 3058]
  duration: 260
  requires: {sensor: 1}
- name: A14
  kind: deliver
  origin: [1001, 756]
  destination: [899, 1048]
  duration: 90
  requires: {capacity: 300}
- name: B15
  kind: deliver
  origin: [3316, 1182]
  destination: [3057, 1483]
  duration: 120
  requires: {capacity: 300}
- name: B16
  kind: deliver
  origin: [3132, 1178]
  destination: [3243, 1377]
  duration: 110
  requires: {capacity: 550}
- name: B17
  kind: survey
  origin: [3034, 1438]
  duration: 370
  requires: {sensor: 1}
- name: F18
  kind: deliver
  origin: [2866, 4819]
  destination: [3056, 5074]
  duration: 100
  requires: {capacity: 650}
- name: D19
  kind: deliver
  origin: [1314, 2794]
  destination: [1008, 2727]
  duration: 110
  requires: {capacity: 200}
- name: B20
  kind: clear
  origin: [3270, 1380]
  duration: 510
  requires: {capacity: 1200, arm: 1}
- name: B21
  kind: deliver
  origin: [3217, 1305]
  destination: [2936, 1253]
  duration: 160
  requires: {capacity: 650}
- name: E22
  kind: clear
  origin: [5009, 3028]
  duration: 420
  requires: {capacity: 1500, arm: 1}
- name: E23
  kind: clear
  origin: [4874, 2872]
  duration: 530
  requires: {capacity: 1200, arm: 1}
- name: C24
  kind: clear
  origin: [5214, 933]
  duration: 550
  requires: {capacity: 500, arm: 1}
- name: B25
  kind: deliver
  origin: [3333, 891]
  destination: [2997, 1074]
  duration: 180
  requires: {capacity: 600}
- name: F26
  kind: survey
  origin: [3412, 5070]
  duration: 330
  requires: {sensor: 1}
- name: B27
  kind: deliver
  origin: [2858, 1175]
  destination: [2825, 1310]
  duration: 170
  requires: {capacity: 350}
- name: A28
  kind: deliver
  origin: [1221, 1043]
  destination: [1397, 757]
  duration: 90
  requires: {capacity: 450}
- name: E29
  kind: clear
  origin: [5146, 2897]
  duration: 300
  requires: {capacity: 1600, arm: 1}
- name: E30
  kind: survey
  origin: [5057, 2963]
  duration: 400
  requires: {sensor: 1}
- name: D31
  kind: deliver
  origin: [790, 2902]
  destination: [1128, 2935]
  duration: 160
  requires: {capacity: 550}
- name: F32
  kind: survey
  origin: [2851, 4841]
  duration: 320
  requires: {sensor: 1}
- name: F33
  kind: survey
  origin: [3140, 5368]
  duration: 200
  requires: {sensor: 1}
- name: D34
  kind: clear
  origin: [927, 2917]
  duration: 420
  requires: {capacity: 2300, arm: 1}
- name: E35
  kind: survey
  origin: [5326, 2980]
  duration: 290
  requires: {sensor: 1}
- name: A36
  kind: clear
  origin: [1057, 1137]
  duration: 360
  requires: {capacity: 1200, arm: 1}
- name: A37
  kind: clear
  origin: [1465, 1219]
  duration: 340
  requires: {capacity: 1900, arm: 1}
- name: D38
  kind: survey
  origin: [1083, 3264]
  duration: 390
  requires: {sensor: 1}
- name: D39
  kind: survey
  origin: [768, 2847]
  duration: 210
  requires: {sensor: 1}
- name: A40
  kind: clear
  origin: [1463, 1106]
  duration: 370
  requires: {capacity: 1400, arm: 1}
