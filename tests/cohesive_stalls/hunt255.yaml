name: hunt255
seed: 255
map: {width: 6, height: 10, explore_time: [1, 3], blocked: [[1, 8], [1, 9], [2, 4], [3, 1], [3, 4], [4, 2], [4, 4], [4, 7], [5, 8]]}
robots: {count: 4, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
