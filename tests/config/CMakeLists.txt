tma_add_test(test_config SOURCES test_config.cpp LIBS tma_adapters_config)
