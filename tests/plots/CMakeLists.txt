# Each benchmark plot's script (bench/plots/) on the CSV committed beside its PNG in docs/:
# a 1200x800 PNG with the first series' colour in it must come out (draws_png.sh). Skipped,
# with the reason, where the interpreter has no matplotlib.
foreach(plot IN ITEMS sky_accuracy:docs/sky-accuracy.csv sky_image_accuracy:docs/sky-image-accuracy.csv
                      gi_accuracy:docs/gi-accuracy.csv sampling_error:docs/sampling/sampling-error.csv)
  string(REPLACE ":" ";" parts ${plot})
  list(GET parts 0 script)
  list(GET parts 1 csv)
  add_test(NAME plot_${script}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/draws_png.sh ${RIBFARM_PLOT_PYTHON}
                   ${PROJECT_SOURCE_DIR}/bench/plots/${script}.py ${PROJECT_SOURCE_DIR}/${csv})
  set_tests_properties(plot_${script} PROPERTIES LABELS unit TIMEOUT 120 SKIP_RETURN_CODE 77)
endforeach()
