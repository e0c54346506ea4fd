name: hunt1776
seed: 1776
map: {width: 15, height: 14, explore_time: [1, 30], blocked: [[2, 11], [3, 11], [5, 8], [6, 11], [7, 13], [10, 7], [10, 8], [10, 13], [11, 4], [11, 5], [14, 2]]}
robots: {count: 9, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
