# a tab before a list entry
# expect: tab_indentation at 6:1: tabs are not allowed for indentation in YAML; indent with spaces
kingen: 1
name: arm
joints:
	- { name: q, type: revolute }
