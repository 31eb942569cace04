add_subdirectory(sim)
add_subdirectory(skitter)
add_subdirectory(spider_asset)
add_subdirectory(view)
