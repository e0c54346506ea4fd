name: hunt190
seed: 190
map: {width: 7, height: 7, explore_time: [1, 30], blocked: [[0, 1], [0, 5], [1, 1], [3, 3], [4, 0], [6, 6]]}
robots: {count: 15, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
