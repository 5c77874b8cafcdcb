# Every cmd_*.cpp registers one sub-command (see command_registry.hpp). They are compiled into
# the executable directly, not into a library, so their static registrations are kept.
file(GLOB BI_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(bridgeinspect main.cpp ${BI_COMMAND_SOURCES})
target_compile_definitions(bridgeinspect PRIVATE BI_VERSION="${PROJECT_VERSION}")
get_property(BI_ALL_MODULE_TARGETS GLOBAL PROPERTY BI_MODULE_TARGETS)
target_link_libraries(bridgeinspect PRIVATE ${BI_ALL_MODULE_TARGETS} CLI11::CLI11 fmt::fmt
                                            nlohmann_json::nlohmann_json bi_warnings bi_sanitize)
target_include_directories(bridgeinspect PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
