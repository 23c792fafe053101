# scripts/cluster/experiment.sbatch on a real single-node Slurm started by
# scripts/cluster/start-slurm (docs/cluster.md, "The single-node check").
# Skipped, not failed, when Slurm does not come up within a minute. Each run
# has its own state folder and free ports, so no lock is needed against
# another run; the TIMEOUT is above the script's own bounded waits (60 s
# start, 120 s unsharded study, 180 s per job), so its cleanup always runs.
add_test(NAME cluster.slurm_job_array_merges_into_the_unsharded_study
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:hapticboard>)
set_tests_properties(cluster.slurm_job_array_merges_into_the_unsharded_study PROPERTIES
                     LABELS slurm TIMEOUT 600 SKIP_RETURN_CODE 77)
