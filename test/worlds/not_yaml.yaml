name: bad
walls: [ {name: w, segment: [0, 0, 1, 0]
