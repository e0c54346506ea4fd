map: {width: 4, height: 4}
robots: {count: 2}
? [a, b]
: 1
