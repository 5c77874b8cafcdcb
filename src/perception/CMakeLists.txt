bi_add_module(perception
  SOURCES config.cpp scan_points.cpp deskew.cpp line_fit.cpp pieces.cpp hough.cpp classifier.cpp
          cues.cpp heading_filter.cpp perception.cpp scan_readers.cpp
  DEPS core geometry)
