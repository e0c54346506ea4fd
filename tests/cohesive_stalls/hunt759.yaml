name: hunt759
seed: 759
map: {width: 6, height: 13, explore_time: [1, 10], blocked: [[0, 2], [0, 5], [0, 7], [1, 7], [1, 9], [2, 1], [4, 0], [4, 1], [4, 2], [4, 9], [5, 9]]}
robots: {count: 5, start: center}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
