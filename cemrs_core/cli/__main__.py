from cemrs_core.cli.main import main

main()
