# swingfree::diagnose — measured runs, the stage separation of their errors, the candidate
# effects, their fits and the diagnosis that ranks them.
swingfree_core_room(diagnose
  SOURCES
    src/diagnosis_run.cpp
    src/diagnosis_stages.cpp
    src/diagnosis_effects.cpp
    src/diagnosis_fit.cpp
    src/diagnosis_track.cpp
    src/diagnosis_own_mode.cpp
    src/diagnosis_free_swing.cpp
    src/diagnosis_tip_compliance.cpp
    src/diagnosis.cpp
  LINKS swingfree::sim Eigen3::Eigen)
