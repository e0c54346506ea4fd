name: hunt181
seed: 181
map: {width: 15, height: 6, explore_time: [1, 3], blocked: [[1, 1], [3, 3], [4, 2], [5, 1], [5, 2], [6, 2], [6, 5], [7, 5], [12, 2], [13, 1], [14, 2], [14, 4]]}
robots: {count: 4, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
