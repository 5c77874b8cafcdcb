lidars: {horizontal: {mount_position_m: [0, 0]}}
