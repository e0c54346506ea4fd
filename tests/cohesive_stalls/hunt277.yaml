name: hunt277
seed: 277
map: {width: 7, height: 7, explore_time: [1, 3], blocked: []}
robots: {count: 6, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
