bi_add_module(planning
  SOURCES plan.cpp plan_json.cpp throw_input_error.cpp structure_view.cpp free_space.cpp reference_graph.cpp
          coverage_problem.cpp sweep_placement.cpp triangle_bvh.cpp
          planner.cpp mission_planning.cpp plan_svg.cpp
  DEPS core geometry bridge gtsp
  PUBLIC_LIBS nlohmann_json::nlohmann_json
  PRIVATE_LIBS fmt::fmt)
