bi_add_module(localization
  SOURCES structure_map.cpp localizer.cpp
  DEPS core geometry bridge perception)
