<?xml version="1.0" encoding="UTF-8" ?>
<!-- Shoal DDS-Security: the participant properties of one identity of a keystore
     made by `shoal keys` (docs/security.md). Shoal's own processes do not read
     this file: given `--secure DIR`, each sets these same properties itself
     (comm/security.cpp), with DIR and its identity filled in. `shoal keys`
     writes this template, filled, into every identity's folder of the keystore
     (DIR/<identity>/secure.xml), for other Fast DDS programs to join a secure
     run with that identity: load it and create the participant with profile
     "shoal_secure_participant". KEYSTORE and IDENTITY are what `shoal keys`
     replaces; the URIs must stay file:// and absolute (Fast DDS 2.9 fails a
     relative one with only a generic error). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="shoal_secure_participant">
      <rtps>
        <propertiesPolicy>
          <properties>
            <!-- Authentication: an X.509 identity signed by the keystore's identity CA. -->
            <property><name>dds.sec.auth.plugin</name><value>builtin.PKI-DH</value></property>
            <property><name>dds.sec.auth.builtin.PKI-DH.identity_ca</name>
              <value>file://KEYSTORE/identity_ca.pem</value></property>
            <property><name>dds.sec.auth.builtin.PKI-DH.identity_certificate</name>
              <value>file://KEYSTORE/IDENTITY/cert.pem</value></property>
            <property><name>dds.sec.auth.builtin.PKI-DH.private_key</name>
              <value>file://KEYSTORE/IDENTITY/key.pem</value></property>
            <!-- Access control: governance (the same file everywhere) and this
                 identity's permissions, both signed by the permissions CA. -->
            <property><name>dds.sec.access.plugin</name><value>builtin.Access-Permissions</value></property>
            <property><name>dds.sec.access.builtin.Access-Permissions.permissions_ca</name>
              <value>file://KEYSTORE/permissions_ca.pem</value></property>
            <property><name>dds.sec.access.builtin.Access-Permissions.governance</name>
              <value>file://KEYSTORE/governance.p7s</value></property>
            <property><name>dds.sec.access.builtin.Access-Permissions.permissions</name>
              <value>file://KEYSTORE/IDENTITY/permissions.p7s</value></property>
            <!-- Encryption of data, discovery and liveliness, as governance asks. -->
            <property><name>dds.sec.crypto.plugin</name><value>builtin.AES-GCM-GMAC</value></property>
          </properties>
        </propertiesPolicy>
      </rtps>
    </participant>
  </profiles>
</dds>
