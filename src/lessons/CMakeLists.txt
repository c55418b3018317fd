# lessons: the lecture's demonstrations as plain models the panels show, without ImGui: the Euler gimbals
# demo and its presets, gimbal rings as world segments, the four-gimbal set, the interpolation player,
# quaternion space and the float-matrix drift experiment.
quatview_module(lessons)
target_link_libraries(lessons PUBLIC math error)
