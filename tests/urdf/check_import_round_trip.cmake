# Checks that `kingen import` loses nothing: for every vendored URDF, the header generated from the spec that
# `kingen import x.urdf` writes equals the header generated from x.urdf itself, byte for byte, in C++ and in C.
# Called by CTest: cmake -DKINGEN=<exe> -DROBOTS=<dir of *.urdf> -DWORK=<scratch dir> -P check_import_round_trip.cmake
file(REMOVE_RECURSE "${WORK}")
file(GLOB robots "${ROBOTS}/*.urdf")
list(LENGTH robots count)
if(count EQUAL 0)
  message(FATAL_ERROR "no URDF found in ${ROBOTS}")
endif()

function(run_kingen)
  execute_process(COMMAND "${KINGEN}" ${ARGN} RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "kingen ${ARGN} failed: ${err}")
  endif()
endfunction()

set(different "")
set(compared 0)
foreach(robot IN LISTS robots)
  get_filename_component(name "${robot}" NAME_WE)
  set(spec "${WORK}/spec/${name}.yaml")
  run_kingen(import "${robot}" -o "${spec}")
  foreach(lang cpp c)
    # --name as kingen_add_kinematics passes it: the spec's name is the robot's (ur5.urdf: robot "ur5", but
    # double_pendulum.urdf: "2dof_planar"), the header's the file's.
    run_kingen(generate "${robot}" --name ${name} --lang ${lang} -o "${WORK}/from_urdf")
    run_kingen(generate "${spec}" --name ${name} --lang ${lang} -o "${WORK}/from_spec")
  endforeach()
  foreach(extension hpp h)
    file(READ "${WORK}/from_urdf/${name}.${extension}" from_urdf)
    file(READ "${WORK}/from_spec/${name}.${extension}" from_spec)
    if(NOT from_urdf STREQUAL from_spec)
      list(APPEND different "${name}.${extension}")
    endif()
    math(EXPR compared "${compared} + 1")
  endforeach()
endforeach()
if(different)
  message(FATAL_ERROR "generate on the imported spec differs from generate on the URDF: ${different}\n"
                      "(compare with: diff ${WORK}/from_urdf/<header> ${WORK}/from_spec/<header>)")
endif()
message(STATUS "kingen import round trip: ${count} URDFs, ${compared} headers byte-identical")
