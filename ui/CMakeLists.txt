# The station's widgets: one static library per folder (DESIGN.md §3), none of them opening a
# socket or a database itself. parkbot_ui is the main window that arranges them.
#   map/     parkbot_ui_map     map view, frame, layers, tile arithmetic
#   models/  parkbot_ui_models  editable field draft, problems model, field files (QtCore only)
#   tools/   parkbot_ui_tools   field editor: map tools, undo commands, field layer, problems panel
#   planning/ parkbot_ui_planning planning panel, its worker, the plan's layers, start tool
add_subdirectory(map)
add_subdirectory(models)
add_subdirectory(tools)
add_subdirectory(livemap)
add_subdirectory(planning)
add_subdirectory(live)
add_subdirectory(security)
add_subdirectory(rtk)
add_subdirectory(review)

add_library(parkbot_ui STATIC
  main_window.cpp
  status_message.cpp
  about_dialog.cpp
  units.cpp
  wheel_guard.cpp
  include/parkbot/ui/units.hpp
  include/parkbot/ui/local_number.hpp
  include/parkbot/ui/main_window.hpp
  include/parkbot/ui/status_message.hpp
  include/parkbot/ui/about_dialog.hpp
  include/parkbot/ui/wheel_guard.hpp
)
target_include_directories(parkbot_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(parkbot_ui PUBLIC parkbot_ui_map parkbot_ui_models parkbot_ui_tools parkbot_ui_livemap parkbot_ui_planning parkbot_ui_live parkbot_ui_security parkbot_ui_rtk parkbot_core parkbot_comms parkbot_records Qt6::Widgets)
set_target_properties(parkbot_ui PROPERTIES AUTOMOC ON)
target_compile_definitions(parkbot_ui PRIVATE PARKBOT_VERSION_STRING="${PROJECT_VERSION}")
parkbot_set_warnings(parkbot_ui)

# Translations live with the widgets (so tests load them too): lupdate reads the sources of
# every ui library, of parkbot_comms (readiness reasons, recorder states) and the station's main.cpp; `cmake --build build --target update_translations`
# refreshes translations/*.ts, and the .qm files are embedded under :/i18n.
set(PARKBOT_TR_SOURCES ${CMAKE_SOURCE_DIR}/app/station/main.cpp)
get_property(_ui_subdirs DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} PROPERTY SUBDIRECTORIES)
set(_ui_targets parkbot_ui parkbot_comms) # comms: readiness reasons, recorder states
foreach(_dir IN LISTS _ui_subdirs)
  get_property(_t DIRECTORY ${_dir} PROPERTY BUILDSYSTEM_TARGETS)
  list(APPEND _ui_targets ${_t})
endforeach()
foreach(_target IN LISTS _ui_targets)
  get_target_property(_srcs ${_target} SOURCES)
  get_target_property(_srcdir ${_target} SOURCE_DIR)
  foreach(_src IN LISTS _srcs)
    if(_src MATCHES "\\.(cpp|hpp)$" AND NOT _src MATCHES "autogen|\\$<")
      cmake_path(ABSOLUTE_PATH _src BASE_DIRECTORY ${_srcdir} NORMALIZE OUTPUT_VARIABLE _abs)
      list(APPEND PARKBOT_TR_SOURCES ${_abs})
    endif()
  endforeach()
endforeach()
qt_add_translations(parkbot_ui
  TS_FILES
    ${CMAKE_SOURCE_DIR}/translations/parkbot_de.ts
    ${CMAKE_SOURCE_DIR}/translations/parkbot_es.ts
  SOURCES ${PARKBOT_TR_SOURCES}
  LUPDATE_OPTIONS -no-obsolete -locations none
  RESOURCE_PREFIX /i18n)
