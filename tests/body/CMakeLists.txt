spinflate_test(test_body
  SOURCES test_ncf_body.cpp
  LIBS spinflate_body)
