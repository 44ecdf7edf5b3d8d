#include "keys_xml.h"

#include "scenario/scenario_bounds.h"

namespace shoal::keys {
namespace {

// Every domain id Shoal accepts (0..kMaxDomainId): a keystore is not tied to one.
const std::string kDomains = "<domains><id_range><min>0</min><max>" + std::to_string(kMaxDomainId) +
                             "</max></id_range></domains>";

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string governance_xml() {
  return std::string(R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_governance.xsd">
  <domain_access_rules>
    <domain_rule>
      )") +
         kDomains + R"(
      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>
      <enable_join_access_control>true</enable_join_access_control>
      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>
      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>
      <rtps_protection_kind>NONE</rtps_protection_kind>
      <topic_access_rules>
        <topic_rule>
          <topic_expression>*</topic_expression>
          <enable_discovery_protection>true</enable_discovery_protection>
          <enable_liveliness_protection>true</enable_liveliness_protection>
          <enable_read_access_control>true</enable_read_access_control>
          <enable_write_access_control>true</enable_write_access_control>
          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>
          <data_protection_kind>ENCRYPT</data_protection_kind>
        </topic_rule>
      </topic_access_rules>
    </domain_rule>
  </domain_access_rules>
</dds>
)";
}

std::string permissions_xml(const Identity& id, const std::string& subject,
                            const std::string& not_before, const std::string& not_after) {
  std::string x = R"(<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-Security/20170801/omg_shared_ca_permissions.xsd">
  <permissions>
    <grant name=")" +
                  escaped(id.name) + R"(">
      <subject_name>)" +
                  escaped(subject) + R"(</subject_name>
      <validity><not_before>)" +
                  not_before + "</not_before><not_after>" + not_after + "</not_after></validity>\n";
  for (const Grant& g : id.grants) {
    const char* kind = g.publish ? "publish" : "subscribe";
    x += "      <allow_rule>\n        " + std::string(kDomains) + "\n        <" + kind +
         "><topics><topic>" + escaped(g.topic) + "</topic></topics>";
    if (!g.partition.empty())
      x += "<partitions><partition>" + escaped(g.partition) + "</partition></partitions>";
    x += "</" + std::string(kind) + ">\n      </allow_rule>\n";
  }
  x += R"(      <default>DENY</default>
    </grant>
  </permissions>
</dds>
)";
  return x;
}

}  // namespace shoal::keys
