# The campaign's library (run lists, shards, reading a child's results, JSON, merge, the page,
# the scheduler with stand-in children that crash or hang) and its command end to end,
# including the page opened in headless Chromium.
bi_add_test(campaign_tests
  SOURCES run_list_test.cpp run_result_test.cpp campaign_json_test.cpp campaign_html_test.cpp
          run_campaign_test.cpp
  LIBS bi::campaign)
bi_add_test(campaign_cli_tests
  SOURCES campaign_cli_test.cpp browser_test.cpp
  LIBS bi::campaign nlohmann_json::nlohmann_json)
# Both run the built program (as a child of the campaign, or as the command under test).
add_dependencies(campaign_tests bridgeinspect)
add_dependencies(campaign_cli_tests bridgeinspect)
