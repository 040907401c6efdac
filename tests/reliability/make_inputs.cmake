# Generates the invalid inputs too big to commit (docs/reliability.md), in ${OUT}:
#   deep_nesting_10000.json   a scene whose "name" is an array nested 10,000 levels deep
#   huge_100mb.json           a 100 MB file (sparse: no disk used), refused from its size alone
#   link_escape/scene.json    a mesh path that leads, through a symbolic link, outside the folder
file(MAKE_DIRECTORY ${OUT})
string(REPEAT "[" 10000 open)
string(REPEAT "]" 10000 close)
file(WRITE ${OUT}/deep_nesting_10000.json
  "{\n  \"version\": 1,\n  \"name\": ${open}${close}\n}\n")
execute_process(COMMAND truncate -s 100M ${OUT}/huge_100mb.json RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "truncate failed: ${rc}")
endif()
file(MAKE_DIRECTORY ${OUT}/link_escape/meshes)
file(MAKE_DIRECTORY ${OUT}/outside)
file(COPY ${DATA}/scenes/valid/meshes/cube.stl DESTINATION ${OUT}/outside)
file(REMOVE ${OUT}/link_escape/meshes/cube.stl)
file(CREATE_LINK ../../outside/cube.stl ${OUT}/link_escape/meshes/cube.stl SYMBOLIC)
file(READ ${DATA}/scenes/invalid/mesh_escapes_folder.json scene)
string(REPLACE "../valid/meshes/cube.stl" "meshes/cube.stl" scene "${scene}")
file(WRITE ${OUT}/link_escape/scene.json "${scene}")
