name: hunt16
seed: 16
map: {width: 11, height: 12, explore_time: [1, 10], blocked: [[0, 2], [0, 3], [0, 4], [0, 6], [3, 7], [4, 3], [4, 5], [9, 4], [9, 10], [10, 0], [10, 2], [10, 3], [10, 11]]}
robots: {count: 33, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
