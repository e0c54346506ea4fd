name: hunt153
seed: 153
map: {width: 13, height: 6, explore_time: [1, 10], blocked: [[1, 5], [3, 1], [6, 1], [6, 4], [6, 5], [8, 2], [9, 4], [10, 4], [12, 1], [12, 4]]}
robots: {count: 4, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
