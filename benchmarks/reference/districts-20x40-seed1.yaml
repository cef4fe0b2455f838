format: 1
name: districts-20x40-seed1
traits: [capacity, arm, sensor]
map:
  bounds: [0, 0, 6000, 6000]
  obstacles:
  - rect: [728, 648, 100, 94]
  - rect: [710, 844, 85, 129]
  - rect: [714, 1044, 91, 98]
  - rect: [912, 647, 114, 97]
  - rect: [1104, 647, 129, 126]
  - rect: [1110, 1063, 75, 84]
  - rect: [3079, 654, 106, 112]
  - rect: [3089, 865, 95, 95]
  - rect: [3068, 1042, 121, 118]
  - rect: [3271, 659, 120, 109]
  - rect: [3279, 840, 114, 100]
  - rect: [4715, 803, 110, 101]
  - rect: [4745, 1027, 77, 79]
  - rect: [4901, 816, 121, 105]
  - rect: [5113, 1017, 65, 96]
  - rect: [766, 2791, 107, 67]
  - rect: [759, 2994, 124, 102]
  - rect: [1204, 2988, 66, 109]
  - rect: [589, 5089, 78, 115]
  - rect: [563, 5282, 75, 114]
  - rect: [754, 4897, 110, 101]
  - rect: [773, 5100, 65, 101]
  - rect: [989, 4914, 71, 66]
  - rect: [965, 5084, 108, 123]
  - rect: [4850, 4872, 106, 128]
  - rect: [4850, 5287, 77, 74]
  - rect: [5084, 4871, 69, 125]
  - rect: [5044, 5073, 111, 73]
  - rect: [5259, 4893, 92, 79]
  - rect: [5241, 5297, 120, 83]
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
- name: truck2
  type: truck
  start: [3060, 3000]
- name: truck3
  type: truck
  start: [3000, 3020]
- name: truck4
  type: truck
  start: [3020, 3020]
- name: truck5
  type: truck
  start: [3040, 3020]
- name: truck6
  type: truck
  start: [3060, 3020]
- name: van2
  type: van
  start: [3000, 3040]
- name: scout2
  type: scout
  start: [3020, 3040]
- name: scout3
  type: scout
  start: [3040, 3040]
- name: scout4
  type: scout
  start: [3060, 3040]
- name: scout5
  type: scout
  start: [3000, 3060]
- name: van3
  type: van
  start: [3020, 3060]
- name: scout6
  type: scout
  start: [3040, 3060]
- name: van4
  type: van
  start: [3060, 3060]
- name: van5
  type: van
  start: [3000, 3080]
- name: truck7
  type: truck
  start: [3020, 3080]
- name: van6
  type: van
  start: [3040, 3080]
- name: truck8
  type: truck
  start: [3060, 3080]
tasks:
- name: A1
  kind: survey
  origin: [889, 751]
  duration: 350
  requires: {sensor: 1}
- name: B2
  kind: survey
  origin: [3086, 820]
  duration: 390
  requires: {sensor: 1}
- name: C3
  kind: clear
  origin: [5121, 835]
  duration: 430
  requires: {capacity: 1600, arm: 1}
- name: D4
  kind: survey
  origin: [943, 3011]
  duration: 150
  requires: {sensor: 1}
- name: E5
  kind: clear
  origin: [923, 5322]
  duration: 470
  requires: {capacity: 2000, arm: 1}
- name: F6
  kind: deliver
  origin: [4855, 5196]
  destination: [5009, 5305]
  duration: 160
  requires: {capacity: 350}
- name: E7
  kind: clear
  origin: [1046, 5425]
  duration: 410
  requires: {capacity: 1900, arm: 1}
- name: B8
  kind: deliver
  origin: [2872, 921]
  destination: [3337, 970]
  duration: 130
  requires: {capacity: 200}
- name: C9
  kind: clear
  origin: [4874, 1163]
  duration: 440
  requires: {capacity: 1900, arm: 1}
- name: B10
  kind: clear
  origin: [2839, 1175]
  duration: 550
  requires: {capacity: 900, arm: 1}
- name: E11
  kind: survey
  origin: [954, 4933]
  duration: 320
  requires: {sensor: 1}
- name: C12
  kind: clear
  origin: [5095, 1016]
  duration: 340
  requires: {capacity: 500, arm: 1}
- name: F13
  kind: clear
  origin: [4829, 5281]
  duration: 350
  requires: {capacity: 2100, arm: 1}
- name: D14
  kind: survey
  origin: [1042, 3134]
  duration: 390
  requires: {sensor: 1}
- name: E15
  kind: deliver
  origin: [718, 5250]
  destination: [902, 5354]
  duration: 100
  requires: {capacity: 800}
- name: D16
  kind: clear
  origin: [779, 2604]
  duration: 500
  requires: {capacity: 1400, arm: 1}
- name: B17
  kind: clear
  origin: [3381, 963]
  duration: 310
  requires: {capacity: 1100, arm: 1}
- name: C18
  kind: clear
  origin: [5123, 931]
  duration: 490
  requires: {capacity: 700, arm: 1}
- name: E19
  kind: deliver
  origin: [835, 5238]
  destination: [549, 5211]
  duration: 110
  requires: {capacity: 200}
- name: B20
  kind: survey
  origin: [3264, 1014]
  duration: 170
  requires: {sensor: 1}
- name: F21
  kind: clear
  origin: [4813, 5053]
  duration: 320
  requires: {capacity: 1000, arm: 1}
- name: E22
  kind: survey
  origin: [641, 4878]
  duration: 250
  requires: {sensor: 1}
- name: B23
  kind: deliver
  origin: [2914, 793]
  destination: [3225, 615]
  duration: 130
  requires: {capacity: 700}
- name: D24
  kind: clear
  origin: [884, 2589]
  duration: 450
  requires: {capacity: 3000, arm: 1}
- name: C25
  kind: deliver
  origin: [5116, 961]
  destination: [5251, 837]
  duration: 70
  requires: {capacity: 450}
- name: C26
  kind: clear
  origin: [4946, 1283]
  duration: 440
  requires: {capacity: 1500, arm: 1}
- name: D27
  kind: clear
  origin: [732, 2908]
  duration: 600
  requires: {capacity: 800, arm: 1}
- name: A28
  kind: clear
  origin: [1221, 889]
  duration: 590
  requires: {capacity: 700, arm: 1}
- name: D29
  kind: survey
  origin: [1042, 2904]
  duration: 150
  requires: {sensor: 1}
- name: F30
  kind: deliver
  origin: [4821, 5375]
  destination: [5274, 5112]
  duration: 170
  requires: {capacity: 200}
- name: B31
  kind: survey
  origin: [3233, 1125]
  duration: 160
  requires: {sensor: 1}
- name: E32
  kind: clear
  origin: [658, 5426]
  duration: 420
  requires: {capacity: 2100, arm: 1}
- name: C33
  kind: deliver
  origin: [4717, 967]
  destination: [5261, 1211]
  duration: 110
  requires: {capacity: 200}
- name: B34
  kind: clear
  origin: [3033, 858]
  duration: 540
  requires: {capacity: 1900, arm: 1}
- name: E35
  kind: deliver
  origin: [1087, 5350]
  destination: [856, 4880]
  duration: 130
  requires: {capacity: 450}
- name: A36
  kind: survey
  origin: [1014, 981]
  duration: 230
  requires: {sensor: 1}
- name: B37
  kind: clear
  origin: [2981, 1101]
  duration: 590
  requires: {capacity: 1700, arm: 1}
- name: F38
  kind: survey
  origin: [5191, 4927]
  duration: 130
  requires: {sensor: 1}
- name: B39
  kind: clear
  origin: [3234, 1194]
  duration: 330
  requires: {capacity: 500, arm: 1}
- name: E40
  kind: clear
  origin: [552, 5231]
  duration: 320
  requires: {capacity: 600, arm: 1}
