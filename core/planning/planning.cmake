# Sources of the coverage planner (core/planning), added to parkbot_core.
target_sources(parkbot_core PRIVATE
)
