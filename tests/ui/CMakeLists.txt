# Unit tests of the command-line helpers.
add_executable(ui_tests test_args.cpp test_json.cpp)
target_link_libraries(ui_tests PRIVATE mimicface_cli Catch2::Catch2WithMain)
catch_discover_tests(ui_tests)

# Command-line behaviour of the mimicface executable: exit codes, usage errors, outputs.
set(mf $<TARGET_FILE:mimicface>)
set(samples ${PROJECT_SOURCE_DIR}/assets/samples)

# mimicface_cli_test(NAME EXIT code [MATCH regex] COMMAND args...): runs mimicface with args and
# passes when it exits with `code` and, if given, its output matches `regex`.
function(mimicface_cli_test)
  cmake_parse_arguments(ARG "" "NAME;EXIT;MATCH" "COMMAND" ${ARGN})
  add_test(NAME cli.${ARG_NAME}
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:mimicface> -DEXPECT=${ARG_EXIT} "-DMATCH=${ARG_MATCH}"
                   "-DARGS=${ARG_COMMAND}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
endfunction()

mimicface_cli_test(NAME help EXIT 0 MATCH "fit-curve.*bench" COMMAND --help)
mimicface_cli_test(NAME unknown-command EXIT 2 MATCH "unknown command 'frobnicate'" COMMAND frobnicate)
mimicface_cli_test(NAME fit-curve.help EXIT 0 MATCH "--end thesis.bessel.natural.tangents" COMMAND fit-curve --help)
mimicface_cli_test(NAME fit-curve.json EXIT 0 MATCH "\"degree\":3,\"knots\":.0,0,0,0,.*\"max_residual\":"
                   COMMAND fit-curve --points ${samples}/ict_jawline.txt --json)
mimicface_cli_test(NAME fit-curve.tangents EXIT 0 MATCH "max_residual"
                   COMMAND fit-curve --points ${samples}/ict_jawline.txt --end tangents --t0 0,-20,1 --t1 0,20,-1 --json)
mimicface_cli_test(NAME fit-curve.unknown-option EXIT 2 MATCH "unknown option --colour" COMMAND fit-curve --points x --colour red)
mimicface_cli_test(NAME fit-curve.bad-param EXIT 2 MATCH "--param: 'spline' is not one of uniform.chord.centripetal"
                   COMMAND fit-curve --points x --param spline)
mimicface_cli_test(NAME fit-curve.bad-tangent EXIT 2 MATCH "--t0: expected x,y,z"
                   COMMAND fit-curve --points x --end tangents --t0 1,2 --t1 1,2,3)
mimicface_cli_test(NAME fit-curve.tangent-without-end EXIT 2 MATCH "--t0 and --t1 need --end tangents"
                   COMMAND fit-curve --points x --t0 1,2,3)
mimicface_cli_test(NAME fit-curve.missing-points EXIT 2 MATCH "--points FILE is required" COMMAND fit-curve --json)
mimicface_cli_test(NAME fit-curve.missing-file EXIT 1 MATCH "/no/such/file.txt: no such file"
                   COMMAND fit-curve --points /no/such/file.txt)
mimicface_cli_test(NAME fit-curve.bad-file EXIT 1 MATCH "bad_points.txt:3: expected 3 numbers x y z, found 2"
                   COMMAND fit-curve --points ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_points.txt)
mimicface_cli_test(NAME fit-curve.coincident EXIT 1 MATCH "point 1 and point 2 coincide"
                   COMMAND fit-curve --points ${CMAKE_CURRENT_SOURCE_DIR}/data/coincident_points.txt)
mimicface_cli_test(NAME fit-curve.zcm EXIT 0 MATCH "wrote .*fit.zcm \\(19 control points"
                   COMMAND fit-curve --points ${samples}/ict_jawline.txt --zcm ${CMAKE_CURRENT_BINARY_DIR}/fit.zcm)
mimicface_cli_test(NAME bench.unknown EXIT 2 MATCH "unknown benchmark 'gpu-magic'" COMMAND bench gpu-magic)
mimicface_cli_test(NAME bench.missing EXIT 2 MATCH "which benchmark" COMMAND bench)
mimicface_cli_test(NAME bench.bad-grid EXIT 2 MATCH "--grid: 1 is outside" COMMAND bench cpu-eval --grid 1)
mimicface_cli_test(NAME bench.cpu-eval EXIT 0 MATCH "\"positions_float_pts_per_s\":[0-9]"
                   COMMAND bench cpu-eval --grid 32 --json)
mimicface_cli_test(NAME bench.fit EXIT 0 MATCH "\"fit_34_curves_ms\":[0-9]" COMMAND bench fit --json)

# mimicface check (ZCM/ZSM validation): valid files exit 0, malformed ones 1 with their errors.
set(io_data ${PROJECT_SOURCE_DIR}/tests/core/io/data)
set(io_corpus ${PROJECT_SOURCE_DIR}/tests/core/io/corpus)
mimicface_cli_test(NAME check.valid-zcm EXIT 0 MATCH "valid ZCM curve model, 1 curve.curve 0 .line.: degree 3, 4 control points, 8 knots"
                   COMMAND check ${io_data}/valid_curve.zcm)
mimicface_cli_test(NAME check.valid-zsm EXIT 0 MATCH "valid ZSM surface model, 1 surface.surface 0 .patch.: degree 1 x 1, 2 x 2 control points"
                   COMMAND check ${io_data}/valid_surface.zsm)
mimicface_cli_test(NAME check.malformed-zsm EXIT 1 MATCH "zsm_point_outside_net.zsm:22: surface 0 control point .2,0. is outside the 2 x 2 net"
                   COMMAND check ${io_corpus}/zsm_point_outside_net.zsm)
mimicface_cli_test(NAME check.malformed-zcm EXIT 1 MATCH "zcm_hostile_point_count.zcm:4: curve 0 control point count 999999999 is over"
                   COMMAND check ${io_corpus}/zcm_hostile_point_count.zcm)
mimicface_cli_test(NAME check.missing-file EXIT 1 MATCH "/no/such/face.zsm: no such file" COMMAND check /no/such/face.zsm)
mimicface_cli_test(NAME check.no-file EXIT 2 MATCH "missing FILE" COMMAND check)
mimicface_cli_test(NAME render.patch EXIT 0 MATCH "device: .*validation: 0 errors.*render_patch.png"
                   COMMAND render ${PROJECT_SOURCE_DIR}/tests/core/io/data/valid_surface.zsm
                           --out ${CMAKE_CURRENT_BINARY_DIR}/render_patch.png --size 160x120 --tess adaptive --validate)
mimicface_cli_test(NAME render.no-out EXIT 2 MATCH "--out FILE.png is required" COMMAND render x.zsm)
mimicface_cli_test(NAME render.bad-size EXIT 2 MATCH "--size: expected WxH" COMMAND render x.zsm --out y.png --size 100)
mimicface_cli_test(NAME render.bad-view EXIT 2 MATCH "unknown view 'back'" COMMAND render x.zsm --out y.png --view back)
mimicface_cli_test(NAME render.bad-tess EXIT 2 MATCH "--tess: 65 is outside" COMMAND render x.zsm --out y.png --tess 65)
mimicface_cli_test(NAME render.missing-model EXIT 1 MATCH "/no/model.zsm: no such file"
                   COMMAND render /no/model.zsm --out ${CMAKE_CURRENT_BINARY_DIR}/never.png)
mimicface_cli_test(NAME render.bad-device EXIT 1 MATCH "no Vulkan device matches 'no-such-gpu'"
                   COMMAND render ${PROJECT_SOURCE_DIR}/tests/core/io/data/valid_surface.zsm --out y.png --device no-such-gpu)

# build-generic (the generic face from the ICT scan, assets/GENERIC_FACE.md).
set(face ${PROJECT_SOURCE_DIR}/assets)
mimicface_cli_test(NAME build-generic.missing-scan EXIT 2 MATCH "--scan OBJ is required" COMMAND build-generic --out x)
mimicface_cli_test(NAME build-generic.bad-landmarks EXIT 1 MATCH "no \"landmarks_multi_pie68\" array"
                   COMMAND build-generic --scan ${face}/third_party/ict-face/neutral_face.obj
                           --landmarks ${face}/third_party/ict-face/LICENSE --out ${CMAKE_CURRENT_BINARY_DIR}/generic)
mimicface_cli_test(NAME build-generic.build EXIT 0 MATCH "34 curves through .* 21 surfaces.*47 shared edges"
                   COMMAND build-generic --scan ${face}/third_party/ict-face/neutral_face.obj
                           --landmarks ${face}/third_party/ict-face/landmarks.json
                           --curves ${face}/generic_face_curves.txt --surfaces ${face}/generic_face_surfaces.txt
                           --out ${CMAKE_CURRENT_BINARY_DIR}/generic)

# build-expressions and render --expression (README "Expressions").
set(face_inputs --model ${face}/generic_face.zsm --scan ${face}/third_party/ict-face/neutral_face.obj
                --landmarks ${face}/third_party/ict-face/landmarks.json --curves ${face}/generic_face_curves.txt
                --surfaces ${face}/generic_face_surfaces.txt)
mimicface_cli_test(NAME build-expressions.build EXIT 0
                   MATCH "jawOpen +0.0[0-7].*wrote .*expressions.zex: 53 units; fit error RMS median 0.00[0-9]+ cm.*largest G0 gap at weight 1 [0-9.]+e-1[0-9] cm"
                   COMMAND build-expressions --displacements ${face}/third_party/ict-face/expressions_displacements.txt
                           ${face_inputs} --out ${CMAKE_CURRENT_BINARY_DIR}/expressions.zex)
mimicface_cli_test(NAME build-expressions.no-shapes EXIT 2 MATCH "give one of --scan-dir DIR and --displacements FILE"
                   COMMAND build-expressions --out x.zex)
mimicface_cli_test(NAME build-expressions.no-out EXIT 2 MATCH "--out FILE is required" COMMAND build-expressions --scan-dir x)
mimicface_cli_test(NAME build-expressions.write-without-objs EXIT 2 MATCH "--write-displacements needs --scan-dir"
                   COMMAND build-expressions --displacements x --write-displacements y --out z)
mimicface_cli_test(NAME build-expressions.bad-shapes EXIT 1 MATCH "generic_face.zsm:[0-9]+: the first line that is not a comment must be 'n VERTICES UNITS'"
                   COMMAND build-expressions --displacements ${face}/generic_face.zsm ${face_inputs} --out ${CMAKE_CURRENT_BINARY_DIR}/never.zex)
mimicface_cli_test(NAME build-expressions.no-objs EXIT 1 MATCH "samples: no .obj files"
                   COMMAND build-expressions --scan-dir ${face}/samples ${face_inputs} --out ${CMAKE_CURRENT_BINARY_DIR}/never.zex)
mimicface_cli_test(NAME render.expression EXIT 0 MATCH "posed with 2 expression weights.*validation: 0 errors.*render_jaw.png"
                   COMMAND render --out ${CMAKE_CURRENT_BINARY_DIR}/render_jaw.png --size 160x120 --view front
                           --expression jawOpen=0.8,mouthSmileLeft=0.5 --validate)
mimicface_cli_test(NAME render.bad-expression EXIT 2 MATCH "--expression: expected NAME=WEIGHT"
                   COMMAND render x.zsm --out y.png --expression jawOpen)
mimicface_cli_test(NAME render.bad-weight EXIT 2 MATCH "--expression jawOpen: 'wide' is not a finite number"
                   COMMAND render x.zsm --out y.png --expression jawOpen=wide)
mimicface_cli_test(NAME render.expressions-alone EXIT 2 MATCH "--expressions needs --expression"
                   COMMAND render x.zsm --out y.png --expressions e.zex)
mimicface_cli_test(NAME render.unknown-expression EXIT 1 MATCH "no expression unit 'frown'"
                   COMMAND render --out ${CMAKE_CURRENT_BINARY_DIR}/never.png --expression frown=1)
mimicface_cli_test(NAME render.expressions-other-model EXIT 1 MATCH "expressions.zex:[0-9]+: the deltas are for a model of 21 surfaces; the model has 1"
                   COMMAND render ${PROJECT_SOURCE_DIR}/tests/core/io/data/valid_surface.zsm --out ${CMAKE_CURRENT_BINARY_DIR}/never.png
                           --expression jawOpen=1)
mimicface_cli_test(NAME export.generic-face EXIT 0 MATCH "wrote .*face.obj: 21 surfaces, 9 x 9 points each"
                   COMMAND export ${PROJECT_SOURCE_DIR}/assets/generic_face.zsm --obj ${CMAKE_CURRENT_BINARY_DIR}/face.obj --tess 9)
mimicface_cli_test(NAME export.no-obj EXIT 2 MATCH "--obj OUT.obj is required" COMMAND export x.zsm)
mimicface_cli_test(NAME export.bad-tess EXIT 2 MATCH "--tess: 1 is outside" COMMAND export x.zsm --obj y.obj --tess 1)
mimicface_cli_test(NAME export.missing-model EXIT 1 MATCH "/no/model.zsm: no such file" COMMAND export /no/model.zsm --obj y.obj)

# CAD export: STEP, IGES, OBJ free-form; OpenCASCADE reads them back in tests/interop.
set(zsm ${PROJECT_SOURCE_DIR}/assets/generic_face.zsm)
mimicface_cli_test(NAME export.step EXIT 0 MATCH "wrote .*face.stp: STEP AP214, 21 surfaces, 34 curves"
                   COMMAND export ${zsm} --step ${CMAKE_CURRENT_BINARY_DIR}/face.stp --with-curves)
mimicface_cli_test(NAME export.iges-obj-nurbs EXIT 0 MATCH "face.igs: IGES 5.3, 3 surfaces, 0 curves.*face_nurbs.obj: OBJ free-form, 3 surfaces"
                   COMMAND export ${zsm} --iges ${CMAKE_CURRENT_BINARY_DIR}/face.igs
                           --obj-nurbs ${CMAKE_CURRENT_BINARY_DIR}/face_nurbs.obj --surfaces "Nose,8,sfRightEye")
mimicface_cli_test(NAME export.curves-file EXIT 0 MATCH "face_curves.stp: STEP AP214, 21 surfaces, 34 curves"
                   COMMAND export ${zsm} --step ${CMAKE_CURRENT_BINARY_DIR}/face_curves.stp
                           --curves ${PROJECT_SOURCE_DIR}/assets/generic_face.zcm)
mimicface_cli_test(NAME export.no-curves-beside EXIT 1 MATCH "valid_surface.zcm: no such file .--with-curves reads the ZCM beside"
                   COMMAND export ${io_data}/valid_surface.zsm --step ${CMAKE_CURRENT_BINARY_DIR}/never.stp --with-curves)
mimicface_cli_test(NAME export.bad-surface EXIT 2 MATCH "--surfaces: no surface is named \"Ear\""
                   COMMAND export ${zsm} --step ${CMAKE_CURRENT_BINARY_DIR}/never.stp --surfaces 8,Ear)
mimicface_cli_test(NAME export.malformed-model EXIT 1 MATCH "zsm_point_outside_net.zsm:22: surface 0 control point"
                   COMMAND export ${io_corpus}/zsm_point_outside_net.zsm --step ${CMAKE_CURRENT_BINARY_DIR}/never.stp)
mimicface_cli_test(NAME export.tess-without-obj EXIT 2 MATCH "--tess applies to the --obj mesh only"
                   COMMAND export ${zsm} --step ${CMAKE_CURRENT_BINARY_DIR}/never.stp --tess 8)
mimicface_cli_test(NAME export.expression EXIT 0 MATCH "wrote .*posed.stp: STEP AP214, 21 surfaces"
                   COMMAND export ${zsm} --step ${CMAKE_CURRENT_BINARY_DIR}/posed.stp --expression jawOpen=0.8,mouthSmile_L=0.5)
mimicface_cli_test(NAME export.expression-unknown EXIT 1 MATCH "grimace.*nothing written"
                   COMMAND export ${zsm} --step ${CMAKE_CURRENT_BINARY_DIR}/never.stp --expression grimace=1)

# mimicface eval: the CPU reference at a parameter (the patch is S(u, v) = (u, v, 0), the curve C(u) = (3u, 0, 0)).
mimicface_cli_test(NAME eval.surface-json EXIT 0
                   MATCH "^\\{\"surface\":0,\"name\":\"patch\",\"u\":0.25,\"v\":0.75,\"point\":\\[0.25,0.75,0\\],\"du\":\\[1,0,0\\],\"dv\":\\[0,1,0\\],\"normal\":\\[0,0,1\\]\\}"
                   COMMAND eval ${io_data}/valid_surface.zsm --surface 0 --uv 0.25,0.75 --json)
mimicface_cli_test(NAME eval.surface-name EXIT 0 MATCH "surface 16 .Nose. at .u, v. = .0.5, 0.25.:.*point .*normal "
                   COMMAND eval ${zsm} --surface sfNose --uv 0.5,0.25)
mimicface_cli_test(NAME eval.curve EXIT 0 MATCH "curve 0 .line. at u = 0.5:.*point   1.5 0 0.*du      3 0 0"
                   COMMAND eval ${io_data}/valid_curve.zcm --curve line --u 0.5)
mimicface_cli_test(NAME eval.curve-json EXIT 0 MATCH "\"point\":\\[1.5,0,0\\],\"du\":\\[3,0,0\\]"
                   COMMAND eval ${io_data}/valid_curve.zcm --curve 0 --u 0.5 --json)
mimicface_cli_test(NAME eval.outside-domain EXIT 1 MATCH "v = 2 is outside surface 0's domain .0, 1."
                   COMMAND eval ${io_data}/valid_surface.zsm --surface 0 --uv 0.5,2)
mimicface_cli_test(NAME eval.unknown-surface EXIT 2 MATCH "--surface: no surface is named \"Ear\""
                   COMMAND eval ${zsm} --surface Ear --uv 0.5,0.5)
mimicface_cli_test(NAME eval.bad-uv EXIT 2 MATCH "--uv: expected u,v, got '0.5'" COMMAND eval ${zsm} --surface 8 --uv 0.5)
mimicface_cli_test(NAME eval.nothing EXIT 2 MATCH "give one of --surface ID.NAME --uv u,v or --curve ID.NAME --u u"
                   COMMAND eval ${zsm})

# fidelity: the generic face against the ICT scan by default; G0 to rounding (~1e-15 cm).
mimicface_cli_test(NAME fidelity.generic-face EXIT 0
                   MATCH "\"rms_cm\":0\\.[0-9]+,\"max_cm\":[0-9.]+.*\"g0_max_cm\":([0-9.]+e-1[0-9]|0),\"g1_max_deg\":[0-9.]+,\"g1_median_deg\":[0-9.]+.*\"vertices_used\":[0-9]+.*\"surfaces\":..\"id\":0,.*\"name\":\"Nostril\""
                   COMMAND fidelity --json)
mimicface_cli_test(NAME fidelity.one-patch EXIT 0 MATCH "0 of 9409 vertices in the modelled region.*0 of 256 boundary samples"
                   COMMAND fidelity ${PROJECT_SOURCE_DIR}/tests/core/io/data/valid_surface.zsm)
mimicface_cli_test(NAME fidelity.bad-samples EXIT 2 MATCH "--samples: 0 is outside" COMMAND fidelity --samples 0)
mimicface_cli_test(NAME fidelity.missing-scan EXIT 1 MATCH "/no/scan.obj: no such file" COMMAND fidelity --scan /no/scan.obj)

# The editor window under Xvfb (scripts/setup installs xvfb); one at a time, as xvfb-run -a races.
# The idle probe leaves the editor alone, moves the pointer and closes the window with X11 calls
# (libx11-dev comes with libglfw3-dev).
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs imgproc)
find_package(X11 REQUIRED)
add_executable(idle_probe editor/idle_probe.cpp)
target_link_libraries(idle_probe PRIVATE X11::X11)
add_executable(editor_tests editor/editor_run.cpp editor/test_editor_window.cpp editor/test_editor_idle.cpp)
target_include_directories(editor_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(editor_tests PRIVATE mimicface_edit opencv_core opencv_imgcodecs opencv_imgproc Catch2::Catch2WithMain)
target_compile_definitions(editor_tests PRIVATE MIMICFACE_EXE="$<TARGET_FILE:mimicface>"
                                                MIMICFACE_IDLE_PROBE="$<TARGET_FILE:idle_probe>"
                                                MIMICFACE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
add_dependencies(editor_tests mimicface idle_probe)
catch_discover_tests(editor_tests PROPERTIES RESOURCE_LOCK xvfb)
add_test(NAME cli.edit.no-display
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY $<TARGET_FILE:mimicface> edit)
set_tests_properties(cli.edit.no-display PROPERTIES PASS_REGULAR_EXPRESSION "no display.*mimicface render")

# Expression playback and glTF export.
set(capture ${samples}/livelink_all_blendshapes_sweep.csv)
mimicface_cli_test(NAME play.frames EXIT 0 MATCH "capture .*3660 frames at 60 fps.*wrote 3 frames \\(96x64, 2 fps.*validation: 0 errors"
                   COMMAND play ${capture} --out ${CMAKE_CURRENT_BINARY_DIR}/play --fps 2 --size 96x64 --start 18 --end 19.5 --validate)
mimicface_cli_test(NAME play.no-out EXIT 2 MATCH "--out DIR is required" COMMAND play ${capture})
mimicface_cli_test(NAME play.bad-fps EXIT 2 MATCH "--fps: 0 is outside" COMMAND play ${capture} --out x --fps 0)
mimicface_cli_test(NAME play.malformed EXIT 1 MATCH "bad_capture.csv:3: JawOpen \\(column 3\\): 'x' is not a number"
                   COMMAND play ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_capture.csv --out ${CMAKE_CURRENT_BINARY_DIR}/never)
mimicface_cli_test(NAME export.gltf EXIT 0 MATCH "wrote .*face.glb: 21 surfaces, .* 53 morph targets, 3660 keyframes"
                   COMMAND export ${face}/generic_face.zsm --gltf ${CMAKE_CURRENT_BINARY_DIR}/face.glb --tess 8
                           --expressions all --animation ${capture})
mimicface_cli_test(NAME export.gltf-units EXIT 0 MATCH "3 morph targets, 0 keyframes"
                   COMMAND export ${face}/generic_face.zsm --gltf ${CMAKE_CURRENT_BINARY_DIR}/units.glb --tess 4
                           --expressions jawOpen,browInnerUp)
mimicface_cli_test(NAME export.gltf-unknown-unit EXIT 2 MATCH "--expressions: no expression unit frown"
                   COMMAND export ${face}/generic_face.zsm --gltf ${CMAKE_CURRENT_BINARY_DIR}/never.glb --expressions frown)
mimicface_cli_test(NAME bench.playback-unknown EXIT 2 MATCH "unknown option --fast" COMMAND bench playback --fast)
# The Khronos glTF-Validator on the export (tests/tools; skipped only without node and npm).
add_test(NAME gltf.validator
         COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/run_gltf_validator.sh $<TARGET_FILE:mimicface> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/gltf)
set_tests_properties(gltf.validator PROPERTIES SKIP_RETURN_CODE 77)
# --video: a clear message without ffmpeg; with it (skipped where it is not installed), an MP4.
add_test(NAME cli.play.video-without-ffmpeg
         COMMAND ${CMAKE_COMMAND} -E env PATH=/nonexistent $<TARGET_FILE:mimicface> play ${capture}
                 --out ${CMAKE_CURRENT_BINARY_DIR}/never --video ${CMAKE_CURRENT_BINARY_DIR}/never.mp4)
set_tests_properties(cli.play.video-without-ffmpeg PROPERTIES PASS_REGULAR_EXPRESSION "--video needs ffmpeg, which is not on PATH")
add_test(NAME cli.play.video
         COMMAND bash -c "command -v ffmpeg >/dev/null || { echo 'SKIPPED: no ffmpeg on PATH'; exit 77; }; \"$0\" play \"$1\" --out \"$2/video\" --fps 4 --size 64x48 --start 17 --end 18 --video \"$2/play.mp4\" && test -s \"$2/play.mp4\""
                 $<TARGET_FILE:mimicface> ${capture} ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(cli.play.video PROPERTIES SKIP_RETURN_CODE 77)

# render --show / --path: lines, points and the compute path, validated.
mimicface_cli_test(NAME render.show EXIT 0 MATCH "validation: 0 errors"
                   COMMAND render --out ${CMAKE_CURRENT_BINARY_DIR}/show.png --size 320x200 --show surfaces,curves,net,points,axes --validate)
mimicface_cli_test(NAME render.compute-path EXIT 0 MATCH "validation: 0 errors"
                   COMMAND render --out ${CMAKE_CURRENT_BINARY_DIR}/compute.png --size 320x200 --path compute --grid 33 --validate)
mimicface_cli_test(NAME render.bad-show EXIT 2 MATCH "--show: 'hair' is not surfaces, curves, net, points, axes or wire"
                   COMMAND render --out x.png --show surfaces,hair)
mimicface_cli_test(NAME render.bad-path EXIT 2 MATCH "--path: 'ray' is not tess or compute" COMMAND render --out x.png --path ray)

# shape and random-face: the identity space (README "Shaping a face").
mimicface_cli_test(NAME shape.identity EXIT 0 MATCH "\"identity\":\\[1,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0\\],\"measurements\":{\"nose_width\":{\"before_cm\":"
                   COMMAND shape ${face}/generic_face.zsm --identity 0=1 --out ${CMAKE_CURRENT_BINARY_DIR}/shaped.zsm --json)
mimicface_cli_test(NAME shape.proportion EXIT 0 MATCH "nose_width +2.506 cm -> +3.006 cm"
                   COMMAND shape ${face}/generic_face.zsm --proportion nose_width=0.5 --out ${CMAKE_CURRENT_BINARY_DIR}/wider.zsm)
mimicface_cli_test(NAME shape.unknown-proportion EXIT 2 MATCH "--proportion: unknown measurement 'nose_wide' \\(known: nose_width, "
                   COMMAND shape ${face}/generic_face.zsm --proportion nose_wide=0.5 --out ${CMAKE_CURRENT_BINARY_DIR}/never.zsm)
mimicface_cli_test(NAME shape.nan-weight EXIT 2 MATCH "--identity weight of mode 3: 'nan' is not a finite number"
                   COMMAND shape ${face}/generic_face.zsm --identity 3=nan --out ${CMAKE_CURRENT_BINARY_DIR}/never.zsm)
mimicface_cli_test(NAME shape.bad-mode EXIT 2 MATCH "--identity mode: 100 is outside \\[0, 99\\]"
                   COMMAND shape ${face}/generic_face.zsm --identity 100=1 --out ${CMAKE_CURRENT_BINARY_DIR}/never.zsm)
mimicface_cli_test(NAME shape.no-out EXIT 2 MATCH "--out FACE.zsm is required" COMMAND shape ${face}/generic_face.zsm)
mimicface_cli_test(NAME shape.missing-model EXIT 1 MATCH "/no/such.zsm: no such file"
                   COMMAND shape /no/such.zsm --identity 0=1 --out ${CMAKE_CURRENT_BINARY_DIR}/never.zsm)
mimicface_cli_test(NAME random-face.json EXIT 0 MATCH "\"seed\":3,\"sigma\":0.5,\"identity\":\\[[-0-9.e]+(,[-0-9.e]+)*\\],\"plausibility\":{\"mahalanobis\":"
                   COMMAND random-face --seed 3 --sigma 0.5 --out ${CMAKE_CURRENT_BINARY_DIR}/random.zsm --json)
mimicface_cli_test(NAME random-face.no-seed EXIT 2 MATCH "--seed N is required" COMMAND random-face --out x.zsm)
mimicface_cli_test(NAME random-face.bad-sigma EXIT 2 MATCH "--sigma: -1 is outside \\[0, 3\\]"
                   COMMAND random-face --seed 1 --sigma -1 --out x.zsm)
mimicface_cli_test(NAME fidelity.faces-from-needed EXIT 1 MATCH "has no faces, so its vertices have no normals: give --faces-from OBJ"
                   COMMAND fidelity ${face}/generic_face.zsm --scan ${CMAKE_CURRENT_SOURCE_DIR}/data/vertices_only.obj)
mimicface_cli_test(NAME fidelity.faces-from-mismatch EXIT 1 MATCH "--faces-from needs the same vertices"
                   COMMAND fidelity ${face}/generic_face.zsm --scan ${CMAKE_CURRENT_SOURCE_DIR}/data/vertices_only.obj
                           --faces-from ${face}/third_party/ict-face/neutral_face.obj)
