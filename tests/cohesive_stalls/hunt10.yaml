name: hunt10
seed: 10
map: {width: 15, height: 5, explore_time: [1, 30], blocked: [[0, 1], [0, 3], [0, 4], [1, 1], [7, 2], [7, 3], [10, 1], [11, 2], [13, 1], [13, 2]]}
robots: {count: 16, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
