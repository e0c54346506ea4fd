name: hunt67
seed: 67
map: {width: 7, height: 6, explore_time: [1, 3], blocked: [[1, 5], [2, 4], [3, 3], [4, 2]]}
robots: {count: 9, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
