nets: {x: {scale: .nan}}
blocks: []
