# a tab after spaces before a key
# expect: tab_indentation at 7:2: tabs are not allowed for indentation in YAML
kingen: 1
name: arm
parameters:
  a: 1
 	b: 2
