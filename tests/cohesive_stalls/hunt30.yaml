name: hunt30
seed: 30
map: {width: 14, height: 9, explore_time: [1, 30], blocked: []}
robots: {count: 4, start: corner}
comm: {range: 1, hop_latency: 0, loss: 0.0, hello_timeout: 5, share: network}
