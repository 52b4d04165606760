# expect: 'constants' must be a mapping of NAME: number
constants: [1, 2]
blocks: []
