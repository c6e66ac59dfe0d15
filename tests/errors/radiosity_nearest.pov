global_settings { radiosity { recursion_limit 1 nearest_count 25 } }
