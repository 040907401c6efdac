# Data the programs read at run time: robot descriptions (URDF and meshes) and the scene JSON Schema.
# The build reads them from the source tree (HBF_RESOURCES_DIR, see core/robot); an installed hbf
# finds them under <prefix>/share/hbf/resources when HBF_RESOURCES_DIR points there.
install(DIRECTORY robots schema DESTINATION share/hbf/resources)
