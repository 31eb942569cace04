add_subdirectory(sim)
add_subdirectory(spider_asset)
