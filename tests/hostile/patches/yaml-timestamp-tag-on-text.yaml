# expect: cannot read 'yesterday' as timestamp
title: !!timestamp yesterday
blocks: []
