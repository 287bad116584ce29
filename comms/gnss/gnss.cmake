# Sources of comms/gnss, added to parkbot_comms.
target_sources(parkbot_comms PRIVATE
)
