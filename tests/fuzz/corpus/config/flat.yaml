---
# a comment
method: fhdof
fhdof.search.ds: 12   # inline comment
out: "out dir/x.csv"
fps: 30
json: true
