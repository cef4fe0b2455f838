format: 1
name: sar-20x40-seed1
traits: [capacity, stretcher, arm, forklift]
map:
  bounds: [0, 0, 7500, 5000]
  obstacles:
  - rect: [311, 311, 334, 371]
  - rect: [435, 865, 237, 249]
  - rect: [401, 1372, 239, 268]
  - rect: [335, 2339, 350, 292]
  - rect: [330, 2870, 213, 247]
  - rect: [319, 3850, 362, 228]
  - rect: [399, 4376, 201, 243]
  - rect: [814, 315, 333, 373]
  - rect: [820, 832, 366, 242]
  - rect: [842, 1320, 270, 288]
  - rect: [847, 1836, 277, 338]
  - rect: [889, 2407, 271, 197]
  - rect: [865, 2925, 260, 201]
  - rect: [930, 3330, 231, 303]
  - rect: [863, 3858, 301, 287]
  - rect: [908, 4443, 200, 218]
  - rect: [1350, 317, 335, 340]
  - rect: [1368, 822, 258, 226]
  - rect: [1363, 1333, 317, 354]
  - rect: [1378, 1810, 307, 242]
  - rect: [1369, 2355, 238, 327]
  - rect: [1380, 2905, 279, 231]
  - rect: [1314, 3311, 376, 374]
  - rect: [1410, 3818, 255, 360]
  - rect: [1320, 4435, 360, 194]
  - rect: [1814, 340, 371, 347]
  - rect: [1905, 921, 241, 236]
  - rect: [1817, 1312, 356, 348]
  - rect: [1825, 1870, 277, 221]
  - rect: [1947, 2320, 196, 322]
  - rect: [1870, 2859, 285, 191]
  - rect: [1837, 3418, 306, 210]
  - rect: [1904, 3844, 194, 328]
  - rect: [1817, 4326, 358, 355]
  - rect: [2445, 378, 241, 255]
  - rect: [2335, 1347, 204, 236]
  - rect: [2312, 2342, 365, 335]
  - rect: [2395, 3383, 203, 270]
  - rect: [2377, 3876, 232, 302]
  - rect: [2333, 4364, 299, 259]
  - rect: [2817, 344, 217, 210]
  - rect: [2922, 851, 223, 249]
  - rect: [2955, 1314, 216, 375]
  - rect: [2851, 1837, 323, 335]
  - rect: [2811, 2340, 377, 321]
  - rect: [2832, 3330, 297, 230]
  - rect: [2943, 3822, 242, 339]
  - rect: [2846, 4323, 341, 290]
  - rect: [3381, 343, 283, 266]
  - rect: [3346, 933, 343, 213]
  - rect: [3311, 1933, 369, 234]
  - rect: [3310, 2313, 376, 376]
  - rect: [3351, 2838, 304, 289]
  - rect: [3366, 3312, 322, 369]
  - rect: [3361, 3826, 318, 334]
  - rect: [3333, 4355, 312, 262]
  - rect: [3846, 402, 193, 193]
  - rect: [3832, 912, 338, 244]
  - rect: [3835, 1447, 326, 229]
  - rect: [3851, 2310, 273, 380]
  - rect: [3895, 2845, 240, 230]
  - rect: [3823, 3414, 343, 271]
  - rect: [3827, 4412, 335, 277]
  - rect: [4366, 833, 281, 217]
  - rect: [4380, 1335, 264, 296]
  - rect: [4326, 1853, 354, 206]
  - rect: [4344, 2332, 244, 340]
  - rect: [4405, 2875, 204, 259]
  - rect: [4336, 3326, 337, 351]
  - rect: [4415, 4370, 196, 278]
  - rect: [4834, 334, 220, 344]
  - rect: [4835, 1310, 287, 380]
  - rect: [4937, 3910, 253, 276]
  - rect: [4861, 4336, 231, 342]
  - rect: [5414, 310, 262, 369]
  - rect: [5458, 1414, 219, 207]
  - rect: [5360, 1850, 315, 240]
  - rect: [5315, 2850, 293, 314]
  - rect: [5319, 3819, 327, 320]
  - rect: [5369, 4325, 216, 193]
  - rect: [5816, 361, 263, 269]
  - rect: [5918, 812, 216, 250]
  - rect: [5821, 1326, 340, 201]
  - rect: [5839, 1826, 342, 333]
  - rect: [5858, 2921, 278, 254]
  - rect: [5872, 3473, 311, 205]
  - rect: [5810, 3835, 380, 212]
  - rect: [5825, 4316, 211, 372]
  - rect: [6312, 413, 310, 214]
  - rect: [6343, 813, 344, 278]
  - rect: [6320, 1329, 318, 356]
  - rect: [6430, 2418, 194, 267]
  - rect: [6318, 2810, 370, 379]
  - rect: [6408, 3861, 202, 275]
  - rect: [6346, 4410, 296, 254]
  - rect: [6847, 447, 299, 238]
  - rect: [6827, 1314, 349, 374]
  - rect: [6839, 1888, 308, 287]
  - rect: [6816, 2333, 370, 227]
  - rect: [6834, 3321, 202, 364]
  - rect: [6810, 4316, 377, 282]
robot_types:
  dumptruck:
    speed: 4
    traits: {capacity: 5000, forklift: 1}
  firetruck:
    speed: 7
    traits: {capacity: 1500, arm: 1, forklift: 1}
  ambulance:
    speed: 8
    traits: {capacity: 2500, stretcher: 1, arm: 1}
robots:
- name: dumptruck1
  type: dumptruck
  start: [4786, 894]
- name: firetruck1
  type: firetruck
  start: [3705, 1838]
- name: ambulance1
  type: ambulance
  start: [4806, 894]
- name: dumptruck2
  type: dumptruck
  start: [3725, 1838]
- name: dumptruck3
  type: dumptruck
  start: [4826, 894]
- name: dumptruck4
  type: dumptruck
  start: [3745, 1838]
- name: firetruck2
  type: firetruck
  start: [4846, 894]
- name: firetruck3
  type: firetruck
  start: [3765, 1838]
- name: ambulance2
  type: ambulance
  start: [4786, 914]
- name: firetruck4
  type: firetruck
  start: [3705, 1858]
- name: firetruck5
  type: firetruck
  start: [4806, 914]
- name: ambulance3
  type: ambulance
  start: [3725, 1858]
- name: ambulance4
  type: ambulance
  start: [4826, 914]
- name: dumptruck5
  type: dumptruck
  start: [3745, 1858]
- name: ambulance5
  type: ambulance
  start: [4846, 914]
- name: ambulance6
  type: ambulance
  start: [3765, 1858]
- name: dumptruck6
  type: dumptruck
  start: [4786, 934]
- name: firetruck6
  type: firetruck
  start: [3705, 1878]
- name: dumptruck7
  type: dumptruck
  start: [4806, 934]
- name: dumptruck8
  type: dumptruck
  start: [3725, 1878]
tasks:
- name: D1
  kind: large_debris
  origin: [1627, 2093]
  destination: [7400, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D2
  kind: large_debris
  origin: [2106, 4701]
  destination: [7400, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D3
  kind: large_debris
  origin: [6803, 1413]
  destination: [7400, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D4
  kind: large_debris
  origin: [2297, 1137]
  destination: [7400, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D5
  kind: large_debris
  origin: [1340, 2335]
  destination: [7400, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D6
  kind: large_debris
  origin: [3738, 946]
  destination: [7400, 100]
  duration: 600
  requires: {capacity: 4200, forklift: 1}
- name: D7
  kind: small_debris
  origin: [6214, 2859]
  destination: [7400, 100]
  duration: 240
  requires: {capacity: 550, arm: 1, forklift: 1}
- name: D8
  kind: small_debris
  origin: [6174, 1572]
  destination: [7400, 100]
  duration: 390
  requires: {capacity: 600, arm: 1, forklift: 1}
- name: D9
  kind: small_debris
  origin: [6887, 903]
  destination: [7400, 100]
  duration: 360
  requires: {capacity: 800, arm: 1, forklift: 1}
- name: D10
  kind: small_debris
  origin: [1238, 1694]
  destination: [7400, 100]
  duration: 320
  requires: {capacity: 650, arm: 1, forklift: 1}
- name: D11
  kind: small_debris
  origin: [3301, 646]
  destination: [7400, 100]
  duration: 360
  requires: {capacity: 1200, arm: 1, forklift: 1}
- name: D12
  kind: small_debris
  origin: [2870, 2260]
  destination: [7400, 100]
  duration: 360
  requires: {capacity: 1150, arm: 1, forklift: 1}
- name: D13
  kind: small_debris
  origin: [2664, 4741]
  destination: [7400, 100]
  duration: 340
  requires: {capacity: 500, arm: 1, forklift: 1}
- name: D14
  kind: small_debris
  origin: [3214, 4822]
  destination: [7400, 100]
  duration: 260
  requires: {capacity: 650, arm: 1, forklift: 1}
- name: D15
  kind: small_debris
  origin: [7197, 301]
  destination: [7400, 100]
  duration: 370
  requires: {capacity: 850, arm: 1, forklift: 1}
- name: D16
  kind: small_debris
  origin: [6214, 4536]
  destination: [7400, 100]
  duration: 300
  requires: {capacity: 700, arm: 1, forklift: 1}
- name: D17
  kind: small_debris
  origin: [7042, 3011]
  destination: [7400, 100]
  duration: 390
  requires: {capacity: 500, arm: 1, forklift: 1}
- name: D18
  kind: small_debris
  origin: [7298, 2169]
  destination: [7400, 100]
  duration: 270
  requires: {capacity: 950, arm: 1, forklift: 1}
- name: D19
  kind: small_debris
  origin: [2905, 1486]
  destination: [7400, 100]
  duration: 350
  requires: {capacity: 1150, arm: 1, forklift: 1}
- name: D20
  kind: small_debris
  origin: [1901, 3153]
  destination: [7400, 100]
  duration: 250
  requires: {capacity: 600, arm: 1, forklift: 1}
- name: C1
  kind: setup_camp
  origin: [4782, 2891]
  duration: 900
  requires: {capacity: 2000, arm: 1}
- name: C2
  kind: setup_camp
  origin: [2891, 3725]
  duration: 900
  requires: {capacity: 2000, arm: 1}
- name: C3
  kind: setup_camp
  origin: [7357, 4571]
  duration: 900
  requires: {capacity: 2000, arm: 1}
- name: C4
  kind: setup_camp
  origin: [3054, 3004]
  duration: 900
  requires: {capacity: 2000, arm: 1}
- name: C5
  kind: setup_camp
  origin: [2268, 480]
  duration: 900
  requires: {capacity: 2000, arm: 1}
- name: H1
  kind: rescue_human
  origin: [2170, 153]
  destination: [100, 4900]
  duration: 300
  requires: {capacity: 170, stretcher: 1}
- name: H2
  kind: rescue_human
  origin: [6208, 3216]
  destination: [100, 4900]
  duration: 300
  requires: {capacity: 130, stretcher: 1}
- name: H3
  kind: rescue_human
  origin: [5314, 3413]
  destination: [100, 4900]
  duration: 200
  requires: {capacity: 200, stretcher: 1}
- name: H4
  kind: rescue_human
  origin: [7283, 2704]
  destination: [100, 4900]
  duration: 200
  requires: {capacity: 140, stretcher: 1}
- name: H5
  kind: rescue_human
  origin: [2647, 2755]
  destination: [100, 4900]
  duration: 300
  requires: {capacity: 200, stretcher: 1}
- name: H6
  kind: rescue_human
  origin: [5035, 3057]
  destination: [100, 4900]
  duration: 220
  requires: {capacity: 100, stretcher: 1}
- name: H7
  kind: rescue_human
  origin: [728, 4048]
  destination: [100, 4900]
  duration: 200
  requires: {capacity: 180, stretcher: 1}
- name: H8
  kind: rescue_human
  origin: [3080, 4303]
  destination: [100, 4900]
  duration: 270
  requires: {capacity: 100, stretcher: 1}
- name: H9
  kind: rescue_human
  origin: [5092, 2475]
  destination: [100, 4900]
  duration: 230
  requires: {capacity: 140, stretcher: 1}
- name: H10
  kind: rescue_human
  origin: [3730, 2565]
  destination: [100, 4900]
  duration: 240
  requires: {capacity: 120, stretcher: 1}
- name: B1
  kind: defuse_bomb
  origin: [2946, 3015]
  duration: 460
  requires: {arm: 1}
- name: B2
  kind: defuse_bomb
  origin: [1228, 1403]
  duration: 600
  requires: {arm: 1}
- name: B3
  kind: defuse_bomb
  origin: [3161, 189]
  duration: 440
  requires: {arm: 1}
- name: B4
  kind: defuse_bomb
  origin: [204, 3200]
  duration: 310
  requires: {arm: 1}
- name: B5
  kind: defuse_bomb
  origin: [4212, 3969]
  duration: 560
  requires: {arm: 1}
precedence:
- [C5, H1]
- [C1, H2]
- [C2, H3]
- [C1, H4]
- [C1, H5]
- [C3, H6]
- [C5, H7]
- [C2, H8]
- [C3, H9]
- [C4, H10]
