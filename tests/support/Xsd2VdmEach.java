/*
 * xsd2vdm (VDMCheck2's converter of FMI XML to VDM-SL values) on many files in one JVM: its own
 * main, called once per file with the arguments VDMCheck gives it. Run as a source file:
 *   java -cp xsd2vdm.jar Xsd2VdmEach.java XSD XML1 VDM1 NAME1 [XML2 VDM2 NAME2 ...]
 * Before each file it prints "converting XML", so that the converter's messages are known by file.
 */
public class Xsd2VdmEach {
    public static void main(String[] args) throws Exception {
        if (args.length < 4 || (args.length - 1) % 3 != 0) {
            System.err.println("usage: Xsd2VdmEach XSD XML VDM NAME [XML VDM NAME ...]");
            System.exit(2);
        }
        for (int i = 1; i < args.length; i += 3) {
            System.out.println("converting " + args[i]);
            System.out.flush();
            xsd2vdm.Xsd2VDM.main(new String[] {"-xsd", args[0], "-xml", args[i], "-vdm", args[i + 1],
                                               "-name", args[i + 2], "-nowarn"});
        }
    }
}
