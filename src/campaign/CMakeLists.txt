bi_add_module(campaign
  SOURCES run_list.cpp child_process.cpp run_result.cpp campaign_json.cpp campaign_html.cpp
          progress.cpp run_campaign.cpp
  DEPS core bridge mission report
  PUBLIC_LIBS nlohmann_json::nlohmann_json
  PRIVATE_LIBS fmt::fmt)
