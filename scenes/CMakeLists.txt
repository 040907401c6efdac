# Scene and problem files: examples (the default push_cabinet.json), the paper's six problems,
# blocks-world problems. Tests read them from the source tree; `cmake --install` copies them.
install(DIRECTORY examples paper blocksworld DESTINATION share/hbf/scenes)
