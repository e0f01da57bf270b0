# The model generator. Its output (the .obj files beside this file) is committed; rerun it
# after changing generate.cpp:  skylit_make_models <source>/models [--lod-report]
add_executable(skylit_make_models generate.cpp)
target_link_libraries(skylit_make_models PRIVATE skylit::scene)
skylit_target_defaults(skylit_make_models)
