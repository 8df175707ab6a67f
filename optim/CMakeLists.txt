# Layer optim: The NLopt gain tuner and the Ceres model identification.
# See cmake/adrc_layer.cmake for what the layer check enforces.
adrc_layer(optim
  DIRS optim/tuner optim/identification
  SOURCES
    tuner/constraint_report.cc
    tuner/deployment_constraint.cc
    tuner/gain_tuner.cc
    tuner/pareto_front.cc
    tuner/pareto_sweep.cc
    tuner/search_space.cc
    tuner/tune_job.cc
    tuner/tuning_objective.cc
    identification/ceres_support.cc
    identification/coordinate_fit.cc
    identification/covariance.cc
    identification/differentiator.cc
    identification/equation_error.cc
    identification/equation_problem.cc
    identification/excitation.cc
    identification/excitation_job.cc
    identification/identifiability.cc
    identification/identification_job.cc
    identification/identification_options.cc
    identification/identification_parameters.cc
    identification/identifier.cc
    identification/motion_excitation.cc
    identification/output_error.cc
  HEADERS
    tuner/constraint_report.h
    tuner/deployment_constraint.h
    tuner/gain_tuner.h
    tuner/pareto_front.h
    tuner/pareto_sweep.h
    tuner/search_space.h
    tuner/tune_job.h
    tuner/tuning_objective.h
    identification/ceres_support.h
    identification/coordinate_fit.h
    identification/covariance.h
    identification/differentiator.h
    identification/equation_error.h
    identification/equation_problem.h
    identification/excitation.h
    identification/excitation_job.h
    identification/identifiability.h
    identification/identification_job.h
    identification/identification_log.h
    identification/identification_model.h
    identification/identification_options.h
    identification/identification_parameters.h
    identification/identification_result.h
    identification/identifier.h
    identification/motion_excitation.h
    identification/output_error.h
  LAYERS batch
  LIBS NLopt::nlopt Ceres::ceres TBB::tbb)
