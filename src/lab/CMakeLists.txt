# lab: every trackball variant on the same pointer path, measured (quatview trackball-lab, the Lab panel).
quatview_module(lab)
target_link_libraries(lab PUBLIC trackball math error)
