# The module graph of DESIGN.md, enforced at configure time: a module may link only the modules
# listed here. In particular perception, control and autonomy can never reach `sim`, so ground
# truth cannot leak into the drone's decisions.
set(BI_ALLOWED_DEPS_core "")
set(BI_ALLOWED_DEPS_geometry "")
set(BI_ALLOWED_DEPS_bridge "core;geometry")
set(BI_ALLOWED_DEPS_gtsp "")
set(BI_ALLOWED_DEPS_planning "core;geometry;bridge;gtsp")
set(BI_ALLOWED_DEPS_perception "core;geometry")
set(BI_ALLOWED_DEPS_localization "core;geometry;bridge;perception")
set(BI_ALLOWED_DEPS_control "core;geometry;perception")
set(BI_ALLOWED_DEPS_autonomy "core;geometry;planning;perception;control;localization")
set(BI_ALLOWED_DEPS_sim "core;geometry;bridge")
set(BI_ALLOWED_DEPS_mission "core;geometry;bridge;planning;perception;localization;control;autonomy;sim")
set(BI_ALLOWED_DEPS_report "core;geometry;bridge;planning;mission;sim")
set(BI_ALLOWED_DEPS_campaign "core;geometry;bridge;planning;mission;report")

function(bi_check_architecture)
  get_property(targets GLOBAL PROPERTY BI_MODULE_TARGETS)
  foreach(target IN LISTS targets)
    string(REGEX REPLACE "^bi_" "" module ${target})
    get_property(deps TARGET ${target} PROPERTY BI_MODULE_DEPS)
    foreach(dep IN LISTS deps)
      if(NOT dep IN_LIST BI_ALLOWED_DEPS_${module})
        message(FATAL_ERROR
          "Module '${module}' may not depend on '${dep}' (DESIGN.md module graph; "
          "allowed: ${BI_ALLOWED_DEPS_${module}}). See cmake/BridgeinspectArchitecture.cmake.")
      endif()
    endforeach()
  endforeach()
endfunction()
