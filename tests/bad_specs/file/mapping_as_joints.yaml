# a mapping as 'joints'
# expect: not_a_list at 5:9: 'joints' must be a list
kingen: 1
name: arm
joints: { name: q, type: revolute }    # <-
