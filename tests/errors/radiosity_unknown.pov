global_settings { radiosity { error_bound 0.3 bounces 2 } }
