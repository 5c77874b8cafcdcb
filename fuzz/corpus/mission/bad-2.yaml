vehicel: {}
