name: hunt289
seed: 289
map: {width: 10, height: 7, explore_time: [1, 30], blocked: [[0, 3]]}
robots: {count: 5, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
