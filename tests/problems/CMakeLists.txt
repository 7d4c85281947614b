exsched_add_test(exsched_test_problems reward_test.cpp problem_test.cpp check_test.cpp team_test.cpp)
