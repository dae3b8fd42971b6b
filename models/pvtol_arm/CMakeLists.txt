# The PVTOL with a rigid or an elastic joint arm (Yüksel & Franchi, hal-01388462).
target_sources(aerocosim_models PRIVATE params.cpp model.cpp grasp.cpp)
