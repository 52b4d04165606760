# expect: YAML: 
blocks:
  - name: A1
     kind: summer
