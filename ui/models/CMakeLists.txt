# parkbot_ui_models: the editor's data, QtCore only (no widgets): the editable field draft
# checked by the core on every change, its problems as a table model, field files.
add_library(parkbot_ui_models STATIC
  field_draft.cpp
  problem_list_model.cpp
  field_files.cpp
  ../include/parkbot/ui/models/field_draft.hpp
  ../include/parkbot/ui/models/problem_list_model.hpp
  ../include/parkbot/ui/models/field_files.hpp
)
target_include_directories(parkbot_ui_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_link_libraries(parkbot_ui_models PUBLIC parkbot_core Qt6::Core)
set_target_properties(parkbot_ui_models PROPERTIES AUTOMOC ON)
parkbot_set_warnings(parkbot_ui_models)
