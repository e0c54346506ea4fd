name: hunt51
seed: 51
map: {width: 9, height: 13, explore_time: [1, 10], blocked: [[2, 0], [2, 1], [2, 2], [2, 3], [2, 4], [2, 5], [2, 6], [2, 7], [2, 9], [2, 10], [2, 11], [2, 12]]}
robots: {count: 38, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
