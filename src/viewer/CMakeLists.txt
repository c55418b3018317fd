# viewer: the viewer's state and its two entries, handle(InputEvent) and frame(); its keys, camera, model
# loading and panels. The same code for the window and for a replayed script.
quatview_module(viewer)
target_link_libraries(viewer PUBLIC input math trackball lab lessons mesh gltf render ui)
