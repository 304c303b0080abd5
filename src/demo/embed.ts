// The embed example: importing the library registers <windshield-rain>; the page's markup does the rest.
import '../entries/element'; // registers <windshield-rain>
