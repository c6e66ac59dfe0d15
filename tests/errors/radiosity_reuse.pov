global_settings {
  radiosity { count 200 minimum_reuse 0.3 maximum_reuse 0.2 }
}
