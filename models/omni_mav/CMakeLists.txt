# The omnidirectional MAV with one actively tilted and three passive pendulum propeller links
# (Ali, Gabellieri & Franchi).
target_sources(aerocosim_models PRIVATE params.cpp model.cpp equilibrium.cpp)
