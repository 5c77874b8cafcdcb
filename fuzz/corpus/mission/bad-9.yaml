clutter: {trees: [{height_m: 5, crown_height_m: 9}]}
