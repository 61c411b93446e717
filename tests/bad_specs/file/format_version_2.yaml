# format version 2
# expect: unsupported_format at 3:9: unsupported spec format 'kingen: 2' (this kingen reads format 1)
kingen: 2
name: arm
joints: []
