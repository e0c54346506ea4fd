name: hunt1401
seed: 1401
map: {width: 13, height: 5, explore_time: [1, 30], blocked: [[1, 2], [2, 2], [3, 3], [5, 2], [7, 3], [10, 4], [12, 4]]}
robots: {count: 8, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
