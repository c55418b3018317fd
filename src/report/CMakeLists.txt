# report: a rotation in every representation as text or JSON (`quatview rotation`, STATE.json); the
# trackball lab's table (`quatview trackball-lab`).
quatview_module(report)
target_link_libraries(report PUBLIC math json lab)
