# Sources of comms/mavlink, added to parkbot_comms.
target_sources(parkbot_comms PRIVATE
)
