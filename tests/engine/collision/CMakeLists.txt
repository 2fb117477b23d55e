lgp_add_test(collision_test analytic_distance_test.cpp face_contact_test.cpp jacobian_test.cpp
              proximity_test.cpp separating_axis_test.cpp)
