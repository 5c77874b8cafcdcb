bi_add_module(bridge
  SOURCES
    surfaces.cpp
    surface_ids.cpp
    model.cpp
    build_surfaces.cpp
    build_solids.cpp
    read_common.cpp
    read_model.cpp
    photo.cpp
    load.cpp
    generate.cpp
  DEPS core geometry
  PRIVATE_LIBS yaml-cpp fmt::fmt)
