include: nope.spec
neat: {population: 1}
runs: [1, 2]
