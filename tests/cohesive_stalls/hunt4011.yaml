name: hunt4011
seed: 4011
map: {width: 6, height: 11, explore_time: [1, 10], blocked: [[4, 0], [4, 2], [4, 3], [4, 4], [4, 5], [4, 6], [4, 7], [4, 8], [4, 9], [4, 10]]}
robots: {count: 7, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
