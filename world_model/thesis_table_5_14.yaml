# Table 5-14 of the thesis: one hundred random commands, counted per primitive
# action, in the lab's simulator and on the real robot Justina (per-attempt
# outcomes of the skills). "ratio" is real successes over simulated successes.
# Copied from the project's seed data (data/seed/thesis_figures.yaml).
# The one source of these figures: world_model/thesis_rates.py reads it for the
# simulator's fault profiles, the evaluation's fake runner and its reports.
navigation:          {sim_success: 80, sim_failure: 20, real_success: 75, real_failure: 25, ratio: 0.94}
object_recognition:  {sim_success: 83, sim_failure: 17, real_success: 59, real_failure: 41, ratio: 0.71}
face_recognition:    {sim_success: 79, sim_failure: 21, real_success: 72, real_failure: 28, ratio: 0.91}
grasp_object:        {sim_success: 88, sim_failure: 12, real_success: 37, real_failure: 63, ratio: 0.42}
place_object:        {sim_success: 92, sim_failure:  8, real_success: 42, real_failure: 58, ratio: 0.46}
speech_recognition:  {sim_success: 95, sim_failure:  5, real_success: 82, real_failure: 18, ratio: 0.86}
