name: hunt36
seed: 36
map: {width: 11, height: 5, explore_time: [1, 3], blocked: [[0, 4], [10, 1]]}
robots: {count: 3, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
