# expect: title is one line of text
title: {pitch: equation}
blocks: []
