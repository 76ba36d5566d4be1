name: ok
duration: 10
description: "\"
