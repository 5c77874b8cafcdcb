# The supervisor adapter joins once the autonomy module builds; until then the loop runs with
# any Autopilot (the tests' scripted ones) and `simulate` says it has none.
set(BI_MISSION_SOURCES settings.cpp sim_sections.cpp tracking.cpp loop.cpp localization_figures.cpp)
set(BI_MISSION_DEPS core geometry bridge planning sim)
if(TARGET bi_autonomy)
  list(APPEND BI_MISSION_SOURCES supervisor_autopilot.cpp fly_bridge.cpp perception_setup.cpp
       autonomy_setup.cpp)
  list(APPEND BI_MISSION_DEPS perception localization control autonomy)
endif()
bi_add_module(mission
  SOURCES ${BI_MISSION_SOURCES}
  DEPS ${BI_MISSION_DEPS}
  PUBLIC_LIBS yaml-cpp
  PRIVATE_LIBS fmt::fmt)
if(TARGET bi_autonomy)
  target_compile_definitions(bi_mission PUBLIC BI_HAVE_SUPERVISOR=1)
endif()
