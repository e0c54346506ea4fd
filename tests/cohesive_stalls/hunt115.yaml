name: hunt115
seed: 115
map: {width: 10, height: 8, explore_time: [1, 3], blocked: []}
robots: {count: 6, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
