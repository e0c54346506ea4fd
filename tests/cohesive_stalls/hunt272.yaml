name: hunt272
seed: 272
map: {width: 13, height: 10, explore_time: [1, 10], blocked: []}
robots: {count: 7, start: line}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
